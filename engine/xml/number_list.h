// The grammar of a list of numbers in an element's text (a vector, breakpoints, a table row): the
// numbers are separated by whitespace, or all of them by commas. A mix ("0,1 0") is refused, since it
// reads as three numbers or as a decimal comma and a second number; so is a comma with no number on
// one side of it.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace kestrel {

enum class ListSeparator { unknown, space, comma };

struct ListError {
    std::string message;
    int line = 0; // line breaks before the fault in the text split
};

// Calls `each` with every word of `text` and the line breaks before it, in order, and stops at the
// first fault. `separator` carries what the element's earlier parts used, so that the rows of one
// table agree; it stays unknown until two numbers meet.
std::optional<ListError> split_number_list(std::string_view text, ListSeparator& separator,
                                           const std::function<void(std::string_view word, int line)>& each);

} // namespace kestrel
