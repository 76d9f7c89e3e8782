#include "xml/xml_edit.h"

#include "xml/error.h"

#include <tinyxml2.h>

#include <charconv>
#include <optional>
#include <string_view>

namespace kestrel {
namespace {

struct Step {
    std::string tag;
    std::string key;   // "" (the only child), "name", "attr" of tag[attr=value]
    std::string value; // the name or the attribute's value
    std::size_t index = 0; // tag[N], from 1
};

struct Path {
    std::vector<Step> steps;
    std::string attribute;
    std::size_t token = 0; // #N, from 1
};

[[noreturn]] void fail(const XmlEdit& e, const std::string& message)
{
    throw LoadError(e.origin_file, e.origin_line, e.origin_element, "path '" + e.path + "': " + message);
}

std::optional<std::size_t> whole_number(std::string_view text)
{
    std::size_t n = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), n);
    if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() || n == 0)
        return std::nullopt;
    return n;
}

Step parse_step(const XmlEdit& e, std::string_view text)
{
    Step s;
    const auto open = text.find('[');
    s.tag = std::string(text.substr(0, open));
    if (s.tag.empty())
        fail(e, "an empty step; a path is tag/tag[name]/...@attribute#N");
    if (open == std::string_view::npos)
        return s;
    if (text.back() != ']')
        fail(e, "'" + std::string(text) + "' has text after its ']'");
    const std::string_view inside = text.substr(open + 1, text.size() - open - 2);
    if (inside.empty())
        fail(e, "'" + std::string(text) + "': empty brackets");
    if (const auto n = whole_number(inside)) {
        s.index = *n;
    } else if (const auto eq = inside.find('='); eq != std::string_view::npos) {
        s.key = std::string(inside.substr(0, eq));
        s.value = std::string(inside.substr(eq + 1));
    } else {
        s.key = "name";
        s.value = std::string(inside);
    }
    return s;
}

Path parse_path(const XmlEdit& e)
{
    Path p;
    std::string_view rest = e.path;
    if (const auto hash = rest.rfind('#'); hash != std::string_view::npos && rest.find(']', hash) == std::string_view::npos) {
        const auto n = whole_number(rest.substr(hash + 1));
        if (!n)
            fail(e, "'#" + std::string(rest.substr(hash + 1)) + "' must be #N with N a whole number from 1");
        p.token = *n;
        rest = rest.substr(0, hash);
    }
    if (const auto at = rest.rfind('@'); at != std::string_view::npos && rest.find(']', at) == std::string_view::npos) {
        p.attribute = std::string(rest.substr(at + 1));
        if (p.attribute.empty())
            fail(e, "'@' names no attribute");
        rest = rest.substr(0, at);
    }
    std::size_t depth = 0, start = 0;
    for (std::size_t i = 0; i <= rest.size(); ++i) {
        if (i < rest.size() && rest[i] == '[')
            ++depth;
        else if (i < rest.size() && rest[i] == ']' && depth > 0)
            --depth;
        else if ((i == rest.size() || rest[i] == '/') && depth == 0) {
            p.steps.push_back(parse_step(e, rest.substr(start, i - start)));
            start = i + 1;
        }
    }
    if (depth != 0)
        fail(e, "a '[' is not closed");
    return p;
}

std::string describe(const tinyxml2::XMLElement* el)
{
    std::string tag = "<" + std::string(el->Name());
    if (const char* name = el->Attribute("name"))
        tag += " name=\"" + std::string(name) + "\"";
    return tag + ">";
}

// What `parent` holds, for a message: "<event name="a">, <event name="b">, <run>".
std::string children_of(const tinyxml2::XMLElement* parent)
{
    std::string out;
    for (const auto* c = parent->FirstChildElement(); c; c = c->NextSiblingElement())
        out += (out.empty() ? "" : ", ") + describe(c);
    return out.empty() ? "no elements" : out;
}

tinyxml2::XMLElement* find(const XmlEdit& e, tinyxml2::XMLElement* parent, const Step& s)
{
    std::vector<tinyxml2::XMLElement*> found;
    for (auto* c = parent->FirstChildElement(s.tag.c_str()); c; c = c->NextSiblingElement(s.tag.c_str())) {
        const char* v = s.key.empty() ? nullptr : c->Attribute(s.key.c_str());
        if (s.key.empty() || (v && s.value == v))
            found.push_back(c);
    }
    const std::string where = describe(parent) + " (line " + std::to_string(parent->GetLineNum()) + ")";
    if (s.index > 0) {
        if (s.index > found.size())
            fail(e, where + " has " + std::to_string(found.size()) + " <" + s.tag + ">, not " + std::to_string(s.index));
        return found[s.index - 1];
    }
    if (found.empty())
        fail(e, where + " has no <" + s.tag + (s.key.empty() ? "" : " " + s.key + "=\"" + s.value + "\"") +
                    ">; it holds " + children_of(parent));
    if (found.size() > 1)
        fail(e, where + " has " + std::to_string(found.size()) + " <" + s.tag + ">; name one as " + s.tag +
                    "[NAME], " + s.tag + "[N] or " + s.tag + "[attribute=value]");
    return found.front();
}

// `text` with its N-th whitespace-separated token replaced by `value`, the rest kept byte for byte.
std::string replace_token(const XmlEdit& e, const std::string& text, std::size_t n, const std::string& value)
{
    std::size_t count = 0;
    for (std::size_t i = 0; i < text.size();) {
        if (text[i] == ' ' || text[i] == '\t' || text[i] == '\r' || text[i] == '\n' || text[i] == ',') {
            ++i;
            continue;
        }
        std::size_t end = i;
        while (end < text.size() && !(text[end] == ' ' || text[end] == '\t' || text[end] == '\r' || text[end] == '\n' ||
                                      text[end] == ','))
            ++end;
        if (++count == n)
            return text.substr(0, i) + value + text.substr(end);
        i = end;
    }
    fail(e, "#" + std::to_string(n) + " is past the end: the text holds " + std::to_string(count) + " numbers");
}

void apply(const XmlEdit& e, tinyxml2::XMLElement* root)
{
    const Path p = parse_path(e);
    auto steps = p.steps;
    if (steps.empty() || steps.front().tag != root->Name() || !steps.front().key.empty() || steps.front().index > 0)
        fail(e, "must start with the root element <" + std::string(root->Name()) + ">");
    tinyxml2::XMLElement* el = root;
    for (std::size_t i = 1; i < steps.size(); ++i)
        el = find(e, el, steps[i]);
    const std::string where = describe(el) + " (line " + std::to_string(el->GetLineNum()) + ")";
    if (!p.attribute.empty()) {
        const char* old = el->Attribute(p.attribute.c_str());
        if (!old)
            fail(e, where + " has no attribute '" + p.attribute + "'");
        if (p.token > 0) {
            if (!e.unit.empty())
                fail(e, "a number inside an attribute takes no unit of its own");
            el->SetAttribute(p.attribute.c_str(), replace_token(e, old, p.token, e.value).c_str());
        } else {
            el->SetAttribute(p.attribute.c_str(), (e.unit.empty() ? e.value : e.value + " " + e.unit).c_str());
        }
        return;
    }
    if (el->FirstChildElement())
        fail(e, where + " holds elements, not a value; name one of " + children_of(el));
    if (p.token > 0) {
        const char* unit = el->Attribute("unit");
        if (!e.unit.empty() && (!unit || e.unit != unit))
            fail(e, "a number inside " + where + " is in the element's unit (" + (unit ? unit : "none") +
                        "), not '" + e.unit + "'");
        el->SetText(replace_token(e, el->GetText() ? el->GetText() : "", p.token, e.value).c_str());
        return;
    }
    el->SetText(e.value.c_str());
    if (!e.unit.empty())
        el->SetAttribute("unit", e.unit.c_str());
}

} // namespace

void apply_edits(tinyxml2::XMLDocument& doc, const std::string& file, const std::vector<XmlEdit>& edits)
{
    tinyxml2::XMLElement* root = doc.RootElement();
    for (const auto& e : edits) {
        if (!root)
            throw LoadError(file, 1, "", "no root element to edit");
        apply(e, root);
    }
}

std::string edits_key(const std::vector<XmlEdit>& edits)
{
    std::string key;
    for (const auto& e : edits)
        key += e.path + '\x1f' + e.value + '\x1f' + e.unit + '\x1e';
    return key;
}

} // namespace kestrel
