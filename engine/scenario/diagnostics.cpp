#include "scenario/diagnostics.hpp"

#include <sstream>

#include "core/printable.hpp"

namespace mast {

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string format_diagnostic(const Diagnostic& d) {
  // a name or key from the file may hold control characters: never print them raw
  return printable(d.path.empty() ? d.message : d.path + ": " + d.message);
}

}  // namespace mast
