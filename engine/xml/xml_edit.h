// Value edits applied to a parsed XML file before it is read: how a batch sweeps a script or an aircraft
// value without a copy of the file. The file's own lines stay where they are, so an error in an edited
// value is still located in the file, and the edit's origin (the batch file's line) is named with it.
//
// A path, relative to the root element (schemas/batch.md, "Paths"):
//     step ( "/" step )* [ "@" attribute ] [ "#" N ]
//     step = tag | tag "[" name "]" | tag "[" N "]" | tag "[" attribute "=" value "]"
// `tag` alone must be the only such child; `tag[name]` the one whose name attribute is `name`; `tag[N]`
// the N-th such child (from 1); `tag[attr=value]` the one whose `attr` is `value`. "@attribute" sets an
// attribute that is there; without it the element's text is set. "#N" sets the N-th
// whitespace-separated number of the text or attribute (a table entry, a vector component).
#pragma once

#include <string>
#include <vector>

namespace tinyxml2 {
class XMLDocument;
}

namespace kestrel {

struct XmlEdit {
    std::string path;
    std::string value; // a number as text, exactly as it is to be read
    std::string unit;  // "" or a unit name: the element's unit attribute, or after an attribute's number
    // Where the edit was asked for, for messages: the batch file, its line and element.
    std::string origin_file;
    int origin_line = 0;
    std::string origin_element;
};

// Applies `edits` in order to `doc`, parsed from `file`. Throws LoadError at the edit's origin for a path
// that names nothing (listing what is there), names several elements, or sets text that holds elements.
void apply_edits(tinyxml2::XMLDocument& doc, const std::string& file, const std::vector<XmlEdit>& edits);

// A stable text of a list of edits (equal edits, equal keys): how a batch tells vehicles apart.
std::string edits_key(const std::vector<XmlEdit>& edits);

} // namespace kestrel
