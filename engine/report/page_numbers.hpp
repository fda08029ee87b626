#pragma once
// Compact numbers in the page data: fixed decimals without trailing zeros (null when not
// finite), times with 10 significant digits.

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace mast::report {

inline void put_fixed(std::string& out, double v, int decimals) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[64];
  int n = std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  if (std::strchr(buf, '.') != nullptr) {
    while (n > 0 && buf[n - 1] == '0') --n;
    if (n > 0 && buf[n - 1] == '.') --n;
  }
  if (n == 2 && buf[0] == '-' && buf[1] == '0') buf[0] = '0', n = 1;
  out.append(buf, static_cast<std::size_t>(n));
}

inline void put_time(std::string& out, double t) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.10g", t);
  out.append(buf, static_cast<std::size_t>(n));
}

/// "name":[v(k0),v(k1),...] over the kept indices; decimals < 0 writes times.
template <class Get>
void put_channel(std::string& out, const char* name, const std::vector<std::size_t>& kept, Get get,
                 int decimals) {
  out += '"';
  out += name;
  out += "\":[";
  for (std::size_t n = 0; n < kept.size(); ++n) {
    if (n) out += ',';
    if (decimals < 0)
      put_time(out, get(kept[n]));
    else
      put_fixed(out, get(kept[n]), decimals);
  }
  out += ']';
}

}  // namespace mast::report
