#include "checkpoint.hpp"

#include <fstream>
#include <sstream>

#include "psd/core/error.hpp"

namespace psd::algo::checkpoint {

void read_adam(const nlohmann::json& j, Adam& a) {
  VectorF m = vector_f(j.at("m")), v = vector_f(j.at("v"));
  if (m.size() != a.m.size() || v.size() != a.v.size()) throw InvalidArgument("optimiser state has another size");
  a.m = std::move(m);
  a.v = std::move(v);
  a.t = j.at("t").get<long>();
}

nlohmann::json read_file(const std::string& path, const std::string& format) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "cannot open checkpoint");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const std::exception& e) {
    throw InputError(path, 0, 0, std::string("checkpoint is not JSON: ") + e.what());
  }
  if (j.value("format", "") != format) throw InputError(path, 0, 0, "not a " + format + " checkpoint");
  return j;
}

}  // namespace psd::algo::checkpoint
