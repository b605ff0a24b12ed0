#include "psd/io/csv.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "psd/core/error.hpp"

namespace psd::io {

namespace {
std::string write_temp(const std::string& name, const std::string& content) {
  const auto path = (std::filesystem::temp_directory_path() / ("psd_csv_test_" + name)).string();
  std::ofstream(path) << content;
  return path;
}

// the one-line message of the InputError thrown for `content`
std::string error_of(const std::string& name, const std::string& content) {
  const std::string path = write_temp(name, content);
  try {
    read_sample_set_csv(path);
  } catch (const InputError& e) {
    return std::string(e.what()).substr(path.size());
  }
  return "no error";
}
}  // namespace

TEST(Csv, ReadsFeaturesWeightsIdsAndLabels) {
  const auto path = write_temp("good.csv", "id,label,white,red,weight\r\na,\"x,y\",1,2,1\nb,z,3.5,-4e1,3\n\n");
  const SampleSet s = read_sample_set_csv(path);
  EXPECT_EQ(s.names(), (std::vector<std::string>{"white", "red"}));
  EXPECT_EQ(s.labels()[0], "x,y");
  EXPECT_EQ(s.ids()[1], "b");
  EXPECT_DOUBLE_EQ(s.features()(1, 1), -40);
  EXPECT_DOUBLE_EQ(s.weights()[1], 0.75);
}

TEST(Csv, Utf8ByteOrderMarkIsStripped) {
  // with the mark left on, the first column was the feature "\xEF\xBB\xBFweight" (a wrong answer, no error)
  const SampleSet s = read_sample_set_csv(write_temp("bom.csv", "\xEF\xBB\xBFweight,x\n1,5\n3,7\n"));
  EXPECT_EQ(s.names(), (std::vector<std::string>{"x"}));
  EXPECT_DOUBLE_EQ(s.weights()[1], 0.75);
}

TEST(Csv, LoneCarriageReturnsEndLines) {
  const SampleSet s = read_sample_set_csv(write_temp("cr.csv", "x,y\r1,2\r3,4\r"));
  EXPECT_EQ(s.size(), 2);
  EXPECT_DOUBLE_EQ(s.features()(1, 0), 3);
  const SampleSet mixed = read_sample_set_csv(write_temp("crlf.csv", "x,y\r\n1,2\n3,4\r5,6"));
  EXPECT_EQ(mixed.size(), 3);
  EXPECT_EQ(error_of("cr_ragged.csv", "x,y\r1,2\r3\r"), ":3: ragged row: expected 2 fields, got 1");
}

TEST(Csv, LeadingAndTrailingTabsAndSpacesAreTrimmedAlike) {
  const SampleSet s = read_sample_set_csv(write_temp("ws.csv", "x,\ty \n\t1 , \t2\t\n"));
  EXPECT_EQ(s.names(), (std::vector<std::string>{"x", "y"}));
  EXPECT_DOUBLE_EQ(s.features()(0, 0), 1);
  EXPECT_DOUBLE_EQ(s.features()(0, 1), 2);
}

TEST(Csv, WeightsWhoseSumOverflowsNameTheFile) {
  // each weight is finite but their sum is inf: it used to fail later as
  // "SampleSet: all weights are zero", without the file
  EXPECT_EQ(error_of("overflow.csv", "x,weight\n1,1e308\n2,1e308\n"),
            ":1:3: the weights sum to more than the largest double; scale them down");
}

TEST(Csv, LineNumbersBeyondTheIntRange) {
  const InputError e("f.csv", 3'000'000'000L, 2, "message");
  EXPECT_EQ(e.line(), 3'000'000'000L);
  EXPECT_STREQ(e.what(), "f.csv:3000000000:2: message");
}

TEST(Csv, WriteThenReadRoundTripsExactly) {
  Matrix f(2, 2);
  f << 0.1, 1.0 / 3, -2e-300, 7;
  const SampleSet s(f, Vector::Constant(2, 0.5), {"p", "q"}, {"m1", "m,2"}, {"i1", "i2"});
  const auto path = (std::filesystem::temp_directory_path() / "psd_csv_roundtrip.csv").string();
  write_sample_set_csv(path, s);
  const SampleSet r = read_sample_set_csv(path);
  EXPECT_EQ(r.features(), s.features());
  EXPECT_EQ(r.labels(), s.labels());
  EXPECT_EQ(r.weights(), s.weights());
}

TEST(Csv, BadInputNamesLineAndColumn) {
  EXPECT_EQ(error_of("empty.csv", ""), ": file is empty (expected a header row)");
  EXPECT_EQ(error_of("header.csv", "a,b\n"), ":1: header only: no data rows");
  EXPECT_EQ(error_of("ragged.csv", "a,b\n1,2\n3\n"), ":3: ragged row: expected 2 fields, got 1");
  EXPECT_EQ(error_of("nonnum.csv", "a,b\n1,x\n"), ":2:3: column 'b': 'x' is not a number");
  EXPECT_EQ(error_of("nan.csv", "a,b\n1,nan\n"), ":2:3: column 'b': 'nan' is not finite");
  EXPECT_EQ(error_of("inf.csv", "a,b\ninf,1\n"), ":2:1: column 'a': 'inf' is not finite");
  EXPECT_EQ(error_of("negw.csv", "a,weight\n1,-1\n"), ":2:3: negative weight -1");
  EXPECT_EQ(error_of("zerow.csv", "a,weight\n1,0\n2,0\n"), ":1:3: all weights are zero");
  EXPECT_EQ(error_of("dup.csv", "a,a\n1,2\n"), ":1:3: duplicate column name 'a'");
  EXPECT_EQ(error_of("nok.csv", "id,weight\nx,1\n"), ":1:1: no feature columns (K = 0): every column is weight, id or label");
  EXPECT_EQ(error_of("missing/none.csv", "x"), ": cannot open file");
}

TEST(Csv, WeightsFileMustHaveTheFeatureColumnsAndNonNegativeEntries) {
  const auto good = write_temp("w.csv", "b,a\n1,0\n0.5,0.5\n");
  const Matrix t = read_weights_csv(good, {"a", "b"});
  EXPECT_EQ(t(0, 0), 0);
  EXPECT_EQ(t(0, 1), 1);
  EXPECT_THROW(read_weights_csv(write_temp("w2.csv", "a,c\n1,0\n"), {"a", "b"}), InputError);
  EXPECT_THROW(read_weights_csv(write_temp("w3.csv", "a,b\n1,-1\n"), {"a", "b"}), InputError);
}

}  // namespace psd::io
