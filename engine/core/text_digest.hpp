#pragma once
// A digest of a text (to notice that an input file changed).

#include <string>

namespace mast {

/// FNV-1a 64-bit digest of a text, as 16 hex digits.
std::string text_digest(const std::string& text);

}  // namespace mast
