#include "wns/pdr/io/network_json.hpp"

#include <nlohmann/json.hpp>

#include <fstream>

namespace wns::pdr::io {
namespace {

using nlohmann::json;

bool read_vector(const json& j, const char* key, Eigen::Index size, Eigen::VectorXd& out, std::string& error) {
  if (!j.contains(key) || !j[key].is_array() || (size >= 0 && static_cast<Eigen::Index>(j[key].size()) != size)) {
    error = std::string("key '") + key + "' missing or of the wrong size";
    return false;
  }
  out.resize(static_cast<Eigen::Index>(j[key].size()));
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    const json& e = j[key][static_cast<std::size_t>(i)];
    if (!e.is_number()) {
      error = std::string("key '") + key + "' holds a non-number";
      return false;
    }
    out(i) = e.get<double>();
  }
  return true;
}

}  // namespace

bool read_network_json(const std::string& path, NetworkWeights& w, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot open " + path;
    return false;
  }
  const json j = json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error = path + ": not a JSON object";
    return false;
  }
  if (j.value("format", std::string()) != "wns-pdr-network/1") {
    error = path + ": key 'format' must be \"wns-pdr-network/1\"";
    return false;
  }
  Eigen::VectorXd mean, scale, b1, w2;
  if (!read_vector(j, "input_mean", kNetworkInputs, mean, error) ||
      !read_vector(j, "input_scale", kNetworkInputs, scale, error) || !read_vector(j, "b1", -1, b1, error) ||
      !read_vector(j, "w2", b1.size(), w2, error)) {
    error = path + ": " + error;
    return false;
  }
  if (!j.contains("w1") || !j["w1"].is_array() || static_cast<Eigen::Index>(j["w1"].size()) != b1.size() ||
      !j.contains("b2") || !j["b2"].is_number()) {
    error = path + ": key 'w1' or 'b2' missing or of the wrong size";
    return false;
  }
  w.w1.resize(b1.size(), kNetworkInputs);
  for (Eigen::Index r = 0; r < b1.size(); ++r) {
    json row_obj = json::object();
    row_obj["row"] = j["w1"][static_cast<std::size_t>(r)];
    Eigen::VectorXd row;
    if (!read_vector(row_obj, "row", kNetworkInputs, row, error)) {
      error = path + ": key 'w1' row " + std::to_string(r) + " malformed";
      return false;
    }
    w.w1.row(r) = row.transpose();
  }
  w.input_mean = mean;
  w.input_scale = scale;
  w.b1 = b1;
  w.w2 = w2;
  w.b2 = j["b2"].get<double>();
  if (!w.valid()) {
    error = path + ": weights not valid (non-positive 'input_scale' or non-finite values)";
    return false;
  }
  return true;
}

std::string network_to_json(const NetworkWeights& w) {
  json j;
  j["format"] = "wns-pdr-network/1";
  j["inputs"] = {"frequency_hz", "vertical_accel_std_mps2", "peak_to_peak_quarter_root"};
  j["input_mean"] = {w.input_mean(0), w.input_mean(1), w.input_mean(2)};
  j["input_scale"] = {w.input_scale(0), w.input_scale(1), w.input_scale(2)};
  j["w1"] = json::array();
  for (int r = 0; r < w.hidden(); ++r) j["w1"].push_back({w.w1(r, 0), w.w1(r, 1), w.w1(r, 2)});
  j["b1"] = std::vector<double>(w.b1.data(), w.b1.data() + w.b1.size());
  j["w2"] = std::vector<double>(w.w2.data(), w.w2.data() + w.w2.size());
  j["b2"] = w.b2;
  return j.dump(2);
}

bool write_network_json(const std::string& path, const NetworkWeights& w, std::string& error) {
  std::ofstream out(path);
  if (!out) {
    error = "cannot write " + path;
    return false;
  }
  out << network_to_json(w) << "\n";
  return static_cast<bool>(out);
}

}  // namespace wns::pdr::io
