// The unit tests' kit: one temporary folder, one way to load an aircraft from text, one minimal
// aircraft to build on and one check of a load error. An aircraft under test is text in memory
// (XmlDocument::from_text); only tests that need files on disk (scripts, outputs, checkpoints, the
// command line, file sizes) write them, into a TempDir.
#pragma once

#include "components/registry.h"
#include "model/vehicle.h"
#include "xml/error.h"

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

namespace kestrel::test {

// A folder of its own under the system temp folder, made by mkdtemp (so that tests run in parallel
// never share one) and removed with everything in it at the end.
class TempDir {
public:
    explicit TempDir(const std::string& tag = "test");
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    // Writes `text` byte for byte to `name` (which may hold subfolders) in the folder; returns its path.
    std::filesystem::path write(const std::string& name, const std::string& text) const;

    std::filesystem::path path;
};

// A file's bytes, all of them (empty when it cannot be read).
std::string read_file(const std::filesystem::path& path);

// The lines of `text`, without their line breaks.
std::vector<std::string> lines_of(const std::string& text);

// The file name load errors of a text give (LoadError::file).
inline const std::string inline_name = "inline.xml";

// A registry with the built-in components, for a test to add its own kinds to.
Registry builtin_registry();

// Loads an aircraft from XML text, with the built-in components or with `registry`.
std::shared_ptr<const Vehicle> load_text(const std::string& xml);
std::shared_ptr<const Vehicle> load_text(const std::string& xml, const Registry& registry);

// The parts of a minimal valid aircraft; a test fills in what it tests. Each is the content of its
// element, which is left out when the content is empty (a <mass> is always there).
struct AircraftParts {
    std::string name = "test";
    std::string mass = R"(<total unit="kg">10</total><inertia unit="kg*m2"><ixx>1</ixx><iyy>1</iyy><izz>1</izz></inertia>)";
    std::string inputs{};     // <signal …/> elements
    std::string components{}; // component elements
    std::string extra{};      // further elements of <aircraft> after <components>, e.g. <limits>
};
// The aircraft as text: the declaration, then <aircraft> with each part on lines of its own.
std::string aircraft_xml(const AircraftParts& parts = {});

// Loading `xml` (with the built-in components, or `registry`) must throw a located LoadError (a line
// above 0) whose what() ("inline.xml:12: error: <wheel name=\"nose\">: …") contains every one of
// `fragments`; returns it for further checks.
LoadError require_load_error(const std::string& xml, std::initializer_list<std::string> fragments);
LoadError require_load_error(const std::string& xml, const Registry& registry,
                             std::initializer_list<std::string> fragments);

// The line (1-based) of the first `marker` in `text`, which must hold it: where an error should point.
int line_of(const std::string& text, const std::string& marker);

} // namespace kestrel::test
