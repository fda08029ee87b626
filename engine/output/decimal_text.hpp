#pragma once
// Decimal text of a double exactly as printf's "%.Nf" and "%.Ng" write it in the C locale (the
// decimal value of the double correctly rounded, ties to even), from its exact binary value
// in 128-bit integer arithmetic: a few times cheaper than std::to_chars for the CSV files'
// numbers (|v| < 2^53, 0 to 19 decimals, 1 to 15 significant digits), to which it hands
// everything else (huge, tiny for %g, infinite, NaN, other precisions).

namespace mast {

/// Longest text either function writes for |v| < 2^53 (sign, 16 integer digits, point, 19
/// decimals); out .. end must hold at least this much, and for any other value what
/// std::to_chars needs (a %.Nf of 1e308 takes 310 + N characters).
constexpr int kDecimalTextFastMax = 40;

/// printf("%.*f", precision, v) at out; returns the end of the text. out .. end must be
/// large enough (see kDecimalTextFastMax); precision >= 0.
char* fixed_text(char* out, char* end, double v, int precision);

/// printf("%.*g", precision, v) at out; returns the end of the text (precision 0 is 1).
char* general_text(char* out, char* end, double v, int precision);

}  // namespace mast
