// A strict XML reader over tinyxml2: every element and attribute that a loader does not ask for is an
// error at the end of the load, and every error names the file, the line and the element.
#pragma once

#include "xml/error.h"
#include "xml/units.h"
#include "xml/xml_edit.h"

#include <tinyxml2.h>

#include <Eigen/Core>

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace kestrel {

class Diagnostics;
class XmlNode;

// Limits that keep a hostile or mistaken file from costing unbounded time or memory.
inline constexpr std::uintmax_t max_xml_file_bytes = 64u * 1024u * 1024u;
// Markup is what costs memory (about 300 bytes per element in the parsed tree and the reader's checks),
// so its amount is bounded too: at most this many '<' in a file. The C172 has under a thousand.
inline constexpr std::size_t max_xml_tags = std::size_t{1} << 20;
// Elements nest at most this many levels, the root being level 1: tinyxml2 counts the document as a
// level and refuses the content of an element one level deeper (XML_ELEMENT_DEPTH_EXCEEDED). The
// reader's own walks of the tree (the unused-element check, accept_subtree, the claims of
// xml/diagnostics.h) recurse once per level and rely on this bound.
inline constexpr int max_xml_depth = ::TINYXML2_MAX_ELEMENT_DEPTH - 2;
static_assert(max_xml_depth <= 1000, "the recursive walks of the parsed tree need a small depth bound");

class XmlDocument {
public:
    // Reads and parses `path`; throws LoadError for a missing, oversized or malformed file.
    explicit XmlDocument(const std::filesystem::path& path);
    // The same with `edits` applied after the parse (xml/xml_edit.h); errors in an edited value are
    // located at the edited element's line of this file.
    XmlDocument(const std::filesystem::path& path, const std::vector<XmlEdit>& edits);
    // Parses `text` held in memory, with the limits and located errors of a file: messages name
    // `display_name` (e.g. "inline.xml") where they would name the file. There is no file, so path()
    // is empty; a reader that resolves a name relative to the document resolves it against the
    // current directory, and one that reads the document again by its path finds nothing.
    static XmlDocument from_text(std::string text, std::string display_name);
    XmlDocument(const XmlDocument&) = delete;
    XmlDocument& operator=(const XmlDocument&) = delete;

    // The root element, which must be named `expected_root`.
    XmlNode root(const char* expected_root);

    // Throws LoadError for the first element or attribute nobody asked for.
    void check_all_used() const;
    // Records every one of them instead (an unknown element's own content is not checked).
    void check_all_used(Diagnostics& diagnostics) const;

    const std::string& file() const { return file_; }
    const std::filesystem::path& path() const { return path_; }
    // The name of the root element, whatever it is (kestrel validate tells the kinds of file by it).
    std::string root_name() const { return doc_.RootElement() ? doc_.RootElement()->Name() : ""; }

private:
    friend class XmlNode;
    struct FromText {};
    XmlDocument(FromText, std::string text, std::string display_name);
    // The checks and the parse common to a file and a text: the tag limit, the XML, one root.
    void parse(const std::string& content);
    struct Seen {
        bool used = false;
        bool text_read = false;
        std::set<std::string, std::less<>> asked_children;
        std::set<std::string, std::less<>> asked_attributes;
    };
    void check_element(const tinyxml2::XMLElement* el, const std::string& parent_path,
                       const std::function<void(const LoadError&)>& report) const;

    std::filesystem::path path_;
    std::string file_;
    tinyxml2::XMLDocument doc_;
    mutable std::map<const tinyxml2::XMLElement*, Seen> seen_;
};

class XmlNode {
public:
    XmlNode(XmlDocument* doc, const tinyxml2::XMLElement* el, std::string path);

    std::string_view name() const { return el_->Name(); }
    int line() const { return el_->GetLineNum(); }
    const std::string& file() const { return doc_->file(); }
    const std::filesystem::path& document_path() const { return doc_->path(); }
    // "<aerodynamics name="body">/<drag>": what error messages call this element.
    const std::string& path() const { return path_; }
    // The element itself, for a reader that walks what it holds (the claims of xml/diagnostics.h).
    const tinyxml2::XMLElement* element() const { return el_; }

    [[noreturn]] void fail(const std::string& message) const;

    // Children. Asking marks the name as known here, so an unknown sibling can list what was expected.
    std::optional<XmlNode> child(const char* name) const;
    XmlNode required_child(const char* name) const;
    std::vector<XmlNode> children(const char* name) const;
    // Every child element, each marked used: for containers whose children are dispatched by name.
    std::vector<XmlNode> all_children() const;
    // Marks the whole subtree as used (for free-text elements such as <description>).
    void accept_subtree() const;

    // Attributes.
    std::optional<std::string> attribute(const char* name) const;
    std::string required_attribute(const char* name) const;
    // One of `choices`; else an error listing them. `fallback` when absent (nullptr: required).
    std::string choice_attribute(const char* name, const std::vector<std::string>& choices,
                                 const char* fallback) const;

    // Text content, trimmed; raw_text() keeps the leading line breaks (for line numbers inside it).
    std::string text() const;
    std::string raw_text() const;

    // The text as one number in SI: `unit="…"` on this element (or `default_unit` when absent) must
    // have dimension `expected`.
    double quantity(const Dimension& expected, const char* default_unit = nullptr) const;
    // A child element's quantity (required / optional).
    double child_quantity(const char* name, const Dimension& expected, const char* default_unit = nullptr) const;
    std::optional<double> optional_child_quantity(const char* name, const Dimension& expected,
                                                  const char* default_unit = nullptr) const;
    // A list of numbers in SI (xml/number_list.h: all separated by whitespace or all by commas);
    // `count` > 0 requires exactly that many.
    std::vector<double> quantities(const Dimension& expected, const char* default_unit = nullptr,
                                   std::size_t count = 0) const;
    Eigen::Vector3d vector3(const Dimension& expected, const char* default_unit = nullptr) const;
    // An attribute holding "55 kt", or a bare "3" in `default_unit` (with no default unit a bare number
    // is accepted only for a dimensionless quantity).
    double attribute_quantity(const char* name, const Dimension& expected, const char* default_unit = nullptr) const;

    // The unit named by this element's `unit` attribute (or `default_unit`), checked against `expected`.
    Unit unit(const Dimension& expected, const char* default_unit) const;
    // `value`, written `number` in this element's unit `u`, in SI; an error at `at_line` (0: this
    // element's line) when it is out of range once converted (checked_si in xml/units.h).
    double si_value(double value, const Unit& u, std::string_view number, const char* default_unit,
                    int at_line = 0) const;

private:
    void mark_used() const;
    XmlDocument* doc_;
    const tinyxml2::XMLElement* el_;
    std::string path_;
};

// Parses one number written in full ("1e-3", "-2.5"); nullopt for anything else.
std::optional<double> parse_number(std::string_view text);

} // namespace kestrel
