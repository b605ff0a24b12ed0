#pragma once
// Eigen column vectors as JSON arrays, so that structs holding them can use
// nlohmann's NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE (learner logs, checkpoints,
// the results the work queue moves between ranks). Doubles keep every bit
// in the binary forms (to_cbor); JSON text keeps them through nlohmann's
// shortest round-trip printing.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <vector>

namespace nlohmann {
template <class Scalar, int Options, int MaxRows>
struct adl_serializer<Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Options, MaxRows, 1>> {
  using V = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Options, MaxRows, 1>;
  static void to_json(json& j, const V& v) { j = std::vector<Scalar>(v.data(), v.data() + v.size()); }
  static void from_json(const json& j, V& v) {
    const auto s = j.get<std::vector<Scalar>>();
    v = Eigen::Map<const V>(s.data(), static_cast<Eigen::Index>(s.size()));
  }
};
}  // namespace nlohmann
