#include "xml/document.h"

#include "xml/diagnostics.h"
#include "xml/text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

namespace kestrel {
namespace {

std::string tag_of(const tinyxml2::XMLElement* el)
{
    std::string tag = "<" + std::string(el->Name());
    if (const char* name = el->Attribute("name"))
        tag += " name=\"" + std::string(name) + "\"";
    return tag + ">";
}

std::string join(const std::set<std::string, std::less<>>& names)
{
    std::string out;
    for (const auto& n : names)
        out += (out.empty() ? "<" : ", <") + n + ">";
    return out;
}

// A file in UTF-16 or UTF-32, or with a NUL byte, would reach tinyxml2 as UTF-8 and fail with a bare
// error code at a misleading line; name what it is instead, at the line of the first NUL.
void check_encoding(const std::string& file, const std::string& content)
{
    struct Mark {
        std::string_view bytes;
        const char* name;
    };
    static constexpr Mark marks[] = {{{"\xFF\xFE\0\0", 4}, "UTF-32 (little-endian)"},
                                     {{"\0\0\xFE\xFF", 4}, "UTF-32 (big-endian)"},
                                     {{"\xFF\xFE", 2}, "UTF-16 (little-endian)"},
                                     {{"\xFE\xFF", 2}, "UTF-16 (big-endian)"}};
    for (const Mark& m : marks)
        if (std::string_view(content).substr(0, m.bytes.size()) == m.bytes)
            throw LoadError(file, 1, "",
                            std::string("malformed XML: the file is ") + m.name +
                                " by its byte-order mark; Kestrel reads UTF-8 only: save it as UTF-8");
    const auto nul = content.find('\0');
    if (nul == std::string::npos)
        return;
    const auto begin = content.begin();
    const auto line = 1 + std::count(begin, begin + static_cast<std::ptrdiff_t>(nul), '\n');
    const auto line_start = content.rfind('\n', nul);
    const auto column = nul - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
    throw LoadError(file, static_cast<int>(line), "",
                    "malformed XML: a NUL byte at column " + std::to_string(column) +
                        "; an XML file is UTF-8 text and has none (is it UTF-16 without a byte-order mark, "
                        "or not text?)");
}

// The same limit for a file and a text, so that both fail alike.
void check_size(const std::string& file, std::uintmax_t size)
{
    if (size > max_xml_file_bytes)
        throw LoadError(file, 0, "", "file is " + std::to_string(size) + " bytes, more than the limit of " +
                                         std::to_string(max_xml_file_bytes) + " bytes for an XML file");
}

} // namespace

XmlDocument::XmlDocument(const std::filesystem::path& path) : path_(path), file_(path.string())
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw LoadError(file_, 0, "", "cannot open file: " +
                                          std::string(std::filesystem::exists(path, ec) ? "not a regular file"
                                                                                         : "no such file"));
    const auto size = std::filesystem::file_size(path, ec);
    if (ec)
        throw LoadError(file_, 0, "", "cannot read file size: " + ec.message());
    check_size(file_, size);
    // Read straight into one string of the known size: a stream buffer and its copy would hold the
    // text twice more while tinyxml2 parses its own.
    std::ifstream in(path, std::ios::binary);
    std::string content(static_cast<std::size_t>(size), '\0');
    in.read(content.data(), static_cast<std::streamsize>(size));
    if (!in || in.gcount() != static_cast<std::streamsize>(size))
        throw LoadError(file_, 0, "", "cannot read file");
    parse(content);
}

XmlDocument::XmlDocument(const std::filesystem::path& path, const std::vector<XmlEdit>& edits) : XmlDocument(path)
{
    apply_edits(doc_, file_, edits);
}

XmlDocument XmlDocument::from_text(std::string text, std::string display_name)
{
    return XmlDocument(FromText{}, std::move(text), std::move(display_name));
}

XmlDocument::XmlDocument(FromText, std::string text, std::string display_name) : file_(std::move(display_name))
{
    check_size(file_, text.size());
    parse(text);
}

void XmlDocument::parse(const std::string& content)
{
    check_encoding(file_, content);
    std::size_t tags = 0;
    for (std::size_t i = 0; i < content.size(); ++i) {
        if (content[i] == '<' && ++tags > max_xml_tags) {
            const auto line = 1 + std::count(content.begin(), content.begin() + static_cast<std::ptrdiff_t>(i), '\n');
            throw LoadError(file_, static_cast<int>(line), "",
                            "more than " + std::to_string(max_xml_tags) +
                                " tags in one file (the limit, which bounds the memory a file can take); "
                                "large data belongs in the text of a <table>");
        }
    }
    if (doc_.Parse(content.data(), content.size()) != tinyxml2::XML_SUCCESS) {
        std::string why = tinyxml2::XMLDocument::ErrorIDToName(doc_.ErrorID());
        if (doc_.ErrorID() == tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED)
            why += ": elements nested more than " + std::to_string(max_xml_depth) +
                   " levels deep, the limit of the XML reader";
        throw LoadError(file_, std::max(1, doc_.ErrorLineNum()), "", "malformed XML: " + why);
    }
    if (const auto* root = doc_.RootElement(); root && root->NextSiblingElement()) {
        const auto* second = root->NextSiblingElement();
        throw LoadError(file_, second->GetLineNum(), tag_of(second),
                        "a second top-level element after </" + std::string(root->Name()) +
                            ">: a file has one root element");
    }
}

XmlNode XmlDocument::root(const char* expected_root)
{
    const tinyxml2::XMLElement* el = doc_.RootElement();
    if (!el)
        throw LoadError(file_, 1, "", std::string("no root element; expected <") + expected_root + ">");
    if (std::string_view(el->Name()) != expected_root)
        throw LoadError(file_, el->GetLineNum(), tag_of(el),
                        std::string("root element must be <") + expected_root + ">");
    XmlNode node(this, el, tag_of(el));
    return node;
}

void XmlDocument::check_all_used() const
{
    if (const auto* el = doc_.RootElement())
        check_element(el, "", [](const LoadError& e) { throw e; });
}

void XmlDocument::check_all_used(Diagnostics& diagnostics) const
{
    if (const auto* el = doc_.RootElement())
        check_element(el, "", [&](const LoadError& e) { diagnostics.add(e); });
}

void XmlDocument::check_element(const tinyxml2::XMLElement* el, const std::string& parent_path,
                                const std::function<void(const LoadError&)>& report) const
{
    const std::string path = parent_path.empty() ? tag_of(el) : parent_path + "/" + tag_of(el);
    const auto it = seen_.find(el);
    if (it == seen_.end() || !it->second.used) {
        const auto* parent = el->Parent() ? el->Parent()->ToElement() : nullptr;
        std::string expected;
        if (parent) {
            const auto pit = seen_.find(parent);
            if (pit != seen_.end() && !pit->second.asked_children.empty())
                expected = "; expected one of " + join(pit->second.asked_children);
        }
        report(LoadError(file_, el->GetLineNum(), parent_path.empty() ? tag_of(el) : parent_path,
                         "unknown element <" + std::string(el->Name()) + ">" + expected));
        return;
    }
    // Every text node, not only the first that GetText() sees: text after a child element is stray too.
    for (const auto* n = el->FirstChild(); n && !it->second.text_read; n = n->NextSibling()) {
        const auto* t = n->ToText();
        const std::string_view text = t ? std::string_view(t->Value()) : std::string_view();
        const std::string_view word = trim_space(text);
        if (word.empty())
            continue;
        // tinyxml2 gives a text node the line of its first character that is not a space.
        report(LoadError(file_, t->GetLineNum(), path, "unexpected text '" + std::string(word) + "': this element takes no text"));
        break;
    }
    for (const auto* attr = el->FirstAttribute(); attr; attr = attr->Next()) {
        if (!it->second.asked_attributes.count(attr->Name())) {
            std::string expected = it->second.asked_attributes.empty()
                                       ? "; this element takes no attributes"
                                       : "; expected one of";
            for (const auto& a : it->second.asked_attributes)
                expected += " " + a;
            report(LoadError(file_, el->GetLineNum(), path,
                             "unknown attribute '" + std::string(attr->Name()) + "'" + expected));
        }
    }
    for (const auto* c = el->FirstChildElement(); c; c = c->NextSiblingElement())
        check_element(c, path, report);
}

XmlNode::XmlNode(XmlDocument* doc, const tinyxml2::XMLElement* el, std::string path)
    : doc_(doc), el_(el), path_(std::move(path))
{
    mark_used();
}

void XmlNode::mark_used() const
{
    auto& seen = doc_->seen_[el_];
    seen.used = true;
    // `name` is part of how messages refer to an element, so it is always a known attribute.
    seen.asked_attributes.insert("name");
}

void XmlNode::fail(const std::string& message) const { throw LoadError(file(), line(), path_, message); }

std::optional<XmlNode> XmlNode::child(const char* name) const
{
    doc_->seen_[el_].asked_children.insert(name);
    const auto* c = el_->FirstChildElement(name);
    if (!c)
        return std::nullopt;
    if (c->NextSiblingElement(name))
        XmlNode(doc_, c->NextSiblingElement(name), path_ + "/" + tag_of(c))
            .fail("<" + std::string(name) + "> may appear only once here");
    return XmlNode(doc_, c, path_ + "/" + tag_of(c));
}

XmlNode XmlNode::required_child(const char* name) const
{
    auto c = child(name);
    if (!c)
        fail("missing required element <" + std::string(name) + ">");
    return *c;
}

std::vector<XmlNode> XmlNode::children(const char* name) const
{
    doc_->seen_[el_].asked_children.insert(name);
    std::vector<XmlNode> out;
    for (const auto* c = el_->FirstChildElement(name); c; c = c->NextSiblingElement(name))
        out.emplace_back(doc_, c, path_ + "/" + tag_of(c));
    return out;
}

std::vector<XmlNode> XmlNode::all_children() const
{
    std::vector<XmlNode> out;
    for (const auto* c = el_->FirstChildElement(); c; c = c->NextSiblingElement())
        out.emplace_back(doc_, c, path_ + "/" + tag_of(c));
    return out;
}

void XmlNode::accept_subtree() const
{
    doc_->seen_[el_].text_read = true;
    for (const auto* c = el_->FirstChildElement(); c; c = c->NextSiblingElement()) {
        XmlNode node(doc_, c, path_ + "/" + tag_of(c));
        doc_->seen_[c].text_read = true;
        for (const auto* a = c->FirstAttribute(); a; a = a->Next())
            doc_->seen_[c].asked_attributes.insert(a->Name());
        node.accept_subtree();
    }
}

std::optional<std::string> XmlNode::attribute(const char* name) const
{
    doc_->seen_[el_].asked_attributes.insert(name);
    if (const char* v = el_->Attribute(name))
        return std::string(v);
    return std::nullopt;
}

std::string XmlNode::required_attribute(const char* name) const
{
    auto v = attribute(name);
    if (!v)
        fail(std::string("missing required attribute '") + name + "'");
    return *v;
}

std::string XmlNode::choice_attribute(const char* name, const std::vector<std::string>& choices,
                                      const char* fallback) const
{
    auto v = attribute(name);
    if (!v) {
        if (!fallback)
            fail(std::string("missing required attribute '") + name + "'");
        return fallback;
    }
    for (const auto& c : choices)
        if (*v == c)
            return *v;
    std::string list;
    for (const auto& c : choices)
        list += (list.empty() ? "'" : ", '") + c + "'";
    fail(std::string("attribute '") + name + "' is '" + *v + "'; expected one of " + list);
}

std::string XmlNode::text() const { return std::string(trim_space(raw_text())); }

std::string XmlNode::raw_text() const
{
    doc_->seen_[el_].text_read = true;
    // Every text node, so that a comment between numbers does not cut the rest off.
    std::string out;
    for (const auto* n = el_->FirstChild(); n; n = n->NextSibling())
        if (const auto* t = n->ToText())
            out += t->Value();
    return out;
}

} // namespace kestrel
