#include "test_kit.h"

#include <catch2/catch.hpp>

#include <stdlib.h> // mkdtemp

#include <algorithm>
#include <fstream>
#include <sstream>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace kestrel::test {

TempDir::TempDir(const std::string& tag)
{
    std::string name = (std::filesystem::temp_directory_path() / ("kestrel-" + tag + "-XXXXXX")).string();
    std::vector<char> chars(name.begin(), name.end());
    chars.push_back('\0');
    if (!mkdtemp(chars.data()))
        throw std::runtime_error("cannot make a temporary folder from " + name);
    path = chars.data();
}

TempDir::~TempDir()
{
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
}

std::vector<std::string> lines_of(const std::string& text)
{
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        out.push_back(line);
    return out;
}

std::string read_file(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::filesystem::path TempDir::write(const std::string& name, const std::string& text) const
{
    const auto file = path / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    out << text;
    if (!out)
        throw std::runtime_error("cannot write " + file.string());
    return file;
}

Registry builtin_registry()
{
    Registry registry;
    register_builtin_components(registry);
    return registry;
}

std::shared_ptr<const Vehicle> load_text(const std::string& xml) { return load_text(xml, builtin_registry()); }

std::shared_ptr<const Vehicle> load_text(const std::string& xml, const Registry& registry)
{
    return load_vehicle_text(xml, inline_name, registry);
}

std::string aircraft_xml(const AircraftParts& parts)
{
    const auto element = [](const char* tag, const std::string& content) {
        return content.empty() ? std::string() : "  <" + std::string(tag) + ">\n" + content + "\n  </" + tag + ">\n";
    };
    return "<?xml version=\"1.0\"?>\n<aircraft name=\"" + parts.name + "\">\n  <mass>" + parts.mass + "</mass>\n" +
           element("inputs", parts.inputs) + element("components", parts.components) +
           (parts.extra.empty() ? "" : parts.extra + "\n") + "</aircraft>\n";
}

LoadError require_load_error(const std::string& xml, std::initializer_list<std::string> fragments)
{
    return require_load_error(xml, builtin_registry(), fragments);
}

LoadError require_load_error(const std::string& xml, const Registry& registry,
                             std::initializer_list<std::string> fragments)
{
    try {
        load_text(xml, registry);
    } catch (const LoadError& e) {
        INFO("the error: " << e.what());
        CHECK(e.file() == inline_name);
        CHECK(e.line() > 0);
        for (const auto& f : fragments)
            CHECK_THAT(std::string(e.what()), Catch::Contains(f));
        return e;
    }
    INFO(xml);
    FAIL("the aircraft loaded; expected a LoadError");
    return LoadError("", 0, "", "");
}

int line_of(const std::string& text, const std::string& marker)
{
    const auto at = text.find(marker);
    REQUIRE(at != std::string::npos);
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

} // namespace kestrel::test
