#include "xml/number_list.h"

namespace kestrel {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

} // namespace

std::optional<ListError> split_number_list(std::string_view text, ListSeparator& separator,
                                           const std::function<void(std::string_view word, int line)>& each)
{
    int line = 0;
    int comma_line = 0;
    bool comma = false;
    std::string_view previous;
    for (std::size_t i = 0; i < text.size();) {
        const char c = text[i];
        if (is_space(c)) {
            line += c == '\n';
            ++i;
            continue;
        }
        if (c == ',') {
            if (previous.empty())
                return ListError{"a comma with no number before it", line};
            if (comma)
                return ListError{"two commas with no number between them, after " + quoted(previous), line};
            comma = true;
            comma_line = line;
            ++i;
            continue;
        }
        std::size_t end = i;
        while (end < text.size() && !is_space(text[end]) && text[end] != ',')
            ++end;
        const std::string_view word = text.substr(i, end - i);
        if (!previous.empty()) {
            const ListSeparator here = comma ? ListSeparator::comma : ListSeparator::space;
            if (separator == ListSeparator::unknown)
                separator = here;
            else if (separator != here)
                return ListError{std::string(here == ListSeparator::comma ? "a comma" : "a space") + " between " +
                                     quoted(previous) + " and " + quoted(word) + " where the numbers before are " +
                                     "separated by " + (here == ListSeparator::comma ? "spaces" : "commas") +
                                     ": separate the numbers of one element all by spaces or all by commas "
                                     "(a decimal takes a point: 0.5)",
                                 line};
        }
        comma = false;
        previous = word;
        each(word, line);
        i = end;
    }
    if (comma)
        return ListError{"a comma with no number after it, after " + quoted(previous), comma_line};
    return std::nullopt;
}

} // namespace kestrel
