#include "xml/diagnostics.h"

#include <algorithm>

namespace kestrel {

void Diagnostics::add(const LoadError& error)
{
    if (const auto* unknown = dynamic_cast<const UnknownNameError*>(&error); unknown && claimed(unknown->name())) {
        ++skipped_;
        return;
    }
    entries_.push_back({error, error.line()});
}

void Diagnostics::element_failed(const LoadError& error, const XmlNode& failed)
{
    add(error);
    claim_subtree(failed);
    excuse(failed);
}

void Diagnostics::element_failed(const LoadError& error, const XmlNode& parent, const char* name)
{
    add(error);
    // children() never fails, where child() would on the repeated one that may have been the error.
    for (const XmlNode& c : parent.children(name)) {
        claim_subtree(c);
        excuse(c);
    }
}

void Diagnostics::skip(const XmlNode& element)
{
    excuse(element);
    ++skipped_;
}

void Diagnostics::excuse(const XmlNode& element)
{
    // Asking for an attribute marks it known; accept_subtree() does so for those below the element.
    for (const auto* a = element.element()->FirstAttribute(); a; a = a->Next())
        element.attribute(a->Name());
    element.accept_subtree();
}

void Diagnostics::claim_subtree(const XmlNode& failed)
{
    const tinyxml2::XMLElement* top = failed.element();
    if (!top->Attribute("name"))
        claims_.insert(top->Name()); // an unnamed component is named after its kind
    const auto walk = [this](const tinyxml2::XMLElement* el, const auto& self) -> void {
        for (const auto* a = el->FirstAttribute(); a; a = a->Next()) {
            const std::string_view value = a->Value();
            if (!value.empty() && (std::string_view(a->Name()) == "name" || value.find('/') != std::string_view::npos)) {
                claims_.insert(std::string(value));
                // A name refused for an empty part ('controls//elevator') claims the name it meant.
                std::string meant;
                for (const char c : value)
                    if (c != '/' || (!meant.empty() && meant.back() != '/'))
                        meant.push_back(c);
                if (!meant.empty() && meant.back() == '/')
                    meant.pop_back();
                if (!meant.empty())
                    claims_.insert(meant);
            }
        }
        for (const auto* c = el->FirstChildElement(); c; c = c->NextSiblingElement())
            self(c, self);
    };
    walk(top, walk);
}

void Diagnostics::merge(const Diagnostics& nested, int line)
{
    for (const LoadError& e : nested.in_file_order())
        entries_.push_back({e, line});
    claims_.insert(nested.claims_.begin(), nested.claims_.end());
    skipped_ += nested.skipped_;
}

bool Diagnostics::claimed(std::string_view name) const
{
    for (const std::string& c : claims_) {
        for (auto at = name.find(c); at != std::string_view::npos; at = name.find(c, at + 1)) {
            const bool starts = at == 0 || name[at - 1] == '/';
            const bool ends = at + c.size() == name.size() || name[at + c.size()] == '/';
            if (starts && ends)
                return true;
        }
    }
    return false;
}

std::vector<LoadError> Diagnostics::in_file_order() const
{
    std::vector<Entry> sorted = entries_;
    std::stable_sort(sorted.begin(), sorted.end(), [](const Entry& a, const Entry& b) { return a.line < b.line; });
    std::vector<LoadError> out;
    out.reserve(sorted.size());
    for (const Entry& e : sorted)
        out.push_back(e.error);
    return out;
}

} // namespace kestrel
