#include "scenario/json_object.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>

namespace mast {

using nlohmann::json;

namespace {

const char* type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

}  // namespace

JsonObject::JsonObject(const json& j, std::string path, Diagnostics& diag)
    : path_(std::move(path)), diag_(&diag) {
  if (j.is_object()) {
    json_ = &j;
  } else {
    diag.add(path_, std::string("must be an object (got ") + type_name(j) + ")");
  }
}

JsonObject::JsonObject(std::string path, Diagnostics& diag)
    : path_(std::move(path)), diag_(&diag) {}

bool JsonObject::has(const std::string& key) const {
  return json_ != nullptr && json_->contains(key);
}

void JsonObject::error(const std::string& key, const std::string& message) const {
  diag_->add(key.empty() ? path_ : path_of(key), message);
}

const json* JsonObject::get(const std::string& key, bool required) {
  if (json_ == nullptr) return nullptr;
  seen_.insert(key);
  auto it = json_->find(key);
  if (it == json_->end()) {
    if (required) error(key, "is required");
    return nullptr;
  }
  return &*it;
}

std::optional<double> JsonObject::number(const std::string& key, bool required) {
  const json* j = get(key, required);
  if (j == nullptr) return std::nullopt;
  if (!j->is_number()) {
    error(key, std::string("must be a number (got ") + type_name(*j) + ")");
    return std::nullopt;
  }
  const double v = j->get<double>();
  if (!std::isfinite(v)) {
    error(key, "must be finite (got " + format_number(v) + ")");
    return std::nullopt;
  }
  return v;
}

std::optional<std::int64_t> JsonObject::integer(const std::string& key, bool required) {
  const json* j = get(key, required);
  if (j == nullptr) return std::nullopt;
  if (!j->is_number_integer()) {
    // show a number as written ("1.0"), so that the message explains itself
    error(key, std::string("must be an integer (got ") + (j->is_number() ? j->dump() : type_name(*j)) +
                   ")");
    return std::nullopt;
  }
  if (j->is_number_unsigned() &&
      j->get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)) {
    error(key, "is out of range (got " + j->dump() + ")");
    return std::nullopt;
  }
  return j->get<std::int64_t>();
}

std::optional<std::string> JsonObject::string(const std::string& key, bool required) {
  const json* j = get(key, required);
  if (j == nullptr) return std::nullopt;
  if (!j->is_string()) {
    error(key, std::string("must be a string (got ") + type_name(*j) + ")");
    return std::nullopt;
  }
  return j->get<std::string>();
}

std::optional<bool> JsonObject::boolean(const std::string& key, bool required) {
  const json* j = get(key, required);
  if (j == nullptr) return std::nullopt;
  if (!j->is_boolean()) {
    error(key, std::string("must be true or false (got ") + type_name(*j) + ")");
    return std::nullopt;
  }
  return j->get<bool>();
}

namespace {

// reads an array of n finite numbers, recording errors per element
bool read_numbers(const json& j, const std::string& path, size_t n, Diagnostics& diag,
                  double* out) {
  if (!j.is_array() || j.size() != n) {
    std::ostringstream m;
    m << "must be an array of " << n << " numbers (got "
      << (j.is_array() ? std::to_string(j.size()) + " elements" : type_name(j)) << ")";
    diag.add(path, m.str());
    return false;
  }
  bool ok = true;
  for (size_t i = 0; i < n; ++i) {
    const std::string p = path + "/" + std::to_string(i);
    if (!j[i].is_number()) {
      diag.add(p, std::string("must be a number (got ") + type_name(j[i]) + ")");
      ok = false;
      continue;
    }
    out[i] = j[i].get<double>();
    if (!std::isfinite(out[i])) {
      diag.add(p, "must be finite (got " + format_number(out[i]) + ")");
      ok = false;
    }
  }
  return ok;
}

}  // namespace

std::optional<Vec3> JsonObject::vec3(const std::string& key, bool required) {
  const json* j = get(key, required);
  if (j == nullptr) return std::nullopt;
  double v[3];
  if (!read_numbers(*j, path_of(key), 3, *diag_, v)) return std::nullopt;
  return Vec3(v[0], v[1], v[2]);
}

std::optional<Quat> JsonObject::quat_wxyz(const std::string& key, bool required) {
  const json* j = get(key, required);
  if (j == nullptr) return std::nullopt;
  double v[4];
  if (!read_numbers(*j, path_of(key), 4, *diag_, v)) return std::nullopt;
  Quat q(v[0], v[1], v[2], v[3]);
  const double n = q.norm();
  if (std::abs(n - 1.0) > 1e-3) {
    error(key, "must be a unit quaternion (w, x, y, z) (got norm " + format_number(n) + ")");
    return std::nullopt;
  }
  q.normalize();
  return q;
}

JsonObject JsonObject::object(const std::string& key, bool required) {
  const json* j = get(key, required);
  if (j == nullptr) return JsonObject(path_of(key), *diag_);
  return JsonObject(*j, path_of(key), *diag_);
}

const json* JsonObject::array(const std::string& key, bool required) {
  const json* j = get(key, required);
  if (j == nullptr) return nullptr;
  if (!j->is_array()) {
    error(key, std::string("must be an array (got ") + type_name(*j) + ")");
    return nullptr;
  }
  return j;
}

void JsonObject::finish() {
  if (json_ == nullptr) return;
  for (auto it = json_->begin(); it != json_->end(); ++it) {
    if (seen_.count(it.key())) continue;
    std::string known;
    for (const auto& k : seen_) known += (known.empty() ? "" : ", ") + k;
    // the key as a JSON Pointer token (RFC 6901): "~" -> "~0", "/" -> "~1"
    std::string token;
    for (char c : it.key()) token += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    diag_->add(path_ + "/" + token, "unknown key (known keys here: " + known + ")");
  }
}

bool JsonObject::check_positive(const std::string& key, const std::optional<double>& v) {
  if (v && !(*v > 0.0)) {
    error(key, "must be > 0 (got " + format_number(*v) + ")");
    return false;
  }
  return true;
}

bool JsonObject::check_non_negative(const std::string& key, const std::optional<double>& v) {
  if (v && !(*v >= 0.0)) {
    error(key, "must be >= 0 (got " + format_number(*v) + ")");
    return false;
  }
  return true;
}

bool JsonObject::check_range(const std::string& key, const std::optional<double>& v, double lo,
                             double hi) {
  if (v && !(*v >= lo && *v <= hi)) {
    error(key, "must be in [" + format_number(lo) + ", " + format_number(hi) + "] (got " +
                   format_number(*v) + ")");
    return false;
  }
  return true;
}

}  // namespace mast
