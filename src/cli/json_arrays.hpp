// Eigen vectors and matrices as JSON arrays (a matrix as an array of rows), in either of
// nlohmann's object types (json sorts keys, ordered_json keeps their order).
#pragma once

namespace biped9::cli {

template <class Json, class V>
Json json_list(const V& v) {
  Json out = Json::array();
  for (int i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

template <class Json, class M>
Json json_rows(const M& m) {
  Json out = Json::array();
  for (int i = 0; i < m.rows(); ++i) out.push_back(json_list<Json>(m.row(i)));
  return out;
}

}  // namespace biped9::cli
