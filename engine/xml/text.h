// Text helpers the readers share.
#pragma once

#include <string_view>

namespace kestrel {

// `s` without its leading and trailing spaces, tabs and line breaks.
constexpr std::string_view trim_space(std::string_view s)
{
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos)
        return {};
    return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

} // namespace kestrel
