// Text for HTML and SVG pages: escaping, and the short numbers written into coordinates and labels.
#pragma once

#include <string>
#include <string_view>

namespace kestrel {

// `text` as XML/HTML character data or attribute value: & < > " ' become references, and the 'h' of
// every "http" (any case) becomes &#104; or &#72;, so a report never holds the string "http" even
// when a file or column is named so (it renders the same).
std::string escape_markup(std::string_view text);

// A coordinate rounded to 0.1 px ("12.3", "-4", never "nan": non-finite values give "0").
std::string coord(double v);

} // namespace kestrel
