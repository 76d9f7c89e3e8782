#include "signals/signal_catalog.h"

#include <algorithm>
#include <stdexcept>

namespace kestrel {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
            diag = up;
        }
    }
    return row[b.size()];
}

bool valid_name(std::string_view name)
{
    if (name.empty() || name.front() == '/' || name.back() == '/' || name.find("//") != std::string_view::npos)
        return false;
    return std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '/' || c == '-' ||
               c == '_' || c == '.';
    });
}

} // namespace

SignalId SignalCatalog::add(SignalInfo info)
{
    if (!valid_name(info.name))
        throw std::invalid_argument("signal name '" + info.name +
                                    "' is not valid: use parts of letters, digits and - _ . separated by single '/', "
                                    "with no empty part and no '/' at either end");
    if (index_.count(info.name))
        throw std::invalid_argument("signal '" + info.name + "' is defined twice");
    const auto id = static_cast<SignalId>(signals_.size());
    index_.emplace(info.name, id);
    signals_.push_back(std::move(info));
    return id;
}

std::optional<SignalId> SignalCatalog::find(std::string_view name) const
{
    const auto it = index_.find(std::string(name));
    if (it == index_.end())
        return std::nullopt;
    return it->second;
}

std::vector<std::string> SignalCatalog::closest(std::string_view name, std::size_t count) const
{
    std::vector<std::pair<std::size_t, const std::string*>> scored;
    scored.reserve(signals_.size());
    for (const auto& s : signals_) {
        // A name that contains the query (or the last part of it) is a better hint than its distance says.
        const auto leaf = name.substr(name.rfind('/') == std::string_view::npos ? 0 : name.rfind('/') + 1);
        std::size_t d = edit_distance(name, s.name);
        if (!leaf.empty() && s.name.find(leaf) != std::string::npos)
            d = std::min(d, s.name.size() - leaf.size()) / 2;
        scored.emplace_back(d, &s.name);
    }
    std::stable_sort(scored.begin(), scored.end(), [](auto& a, auto& b) { return a.first < b.first; });
    std::vector<std::string> out;
    for (std::size_t i = 0; i < scored.size() && i < count; ++i)
        out.push_back(*scored[i].second);
    return out;
}

std::string unknown_signal_message(const SignalCatalog& catalog, std::string_view name)
{
    std::string msg = "unknown signal '" + std::string(name) + "'";
    const auto near = catalog.closest(name);
    if (!near.empty()) {
        msg += "; closest known:";
        for (std::size_t i = 0; i < near.size(); ++i)
            msg += (i ? ", " : " ") + near[i];
    }
    return msg + " (kestrel signals FILE lists them all)";
}

} // namespace kestrel
