// The engine's folders are its layers: math, earth, atmosphere, xml at the bottom; signals,
// dynamics and components above them; model, sim, trim, script and io on top. No folder may reach
// one that reaches it back: this test reads every #include under engine/ and fails on a cycle.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <string>

namespace fs = std::filesystem;

TEST_CASE("no include cycle between the engine's folders", "[architecture]")
{
    const fs::path engine = fs::path(KESTREL_SOURCE_DIR) / "engine";
    std::map<std::string, std::set<std::string>> uses; // folder → folders it includes from
    const std::regex include(R"re(^\s*#\s*include\s+"([a-z_]+)/)re");
    for (const auto& entry : fs::recursive_directory_iterator(engine)) {
        if (!entry.is_regular_file())
            continue;
        const auto ext = entry.path().extension();
        if (ext != ".h" && ext != ".cpp" && ext != ".inc")
            continue;
        const std::string folder = fs::relative(entry.path(), engine).begin()->string();
        if (folder == entry.path().filename())
            continue; // a file at engine/ itself
        std::ifstream in(entry.path());
        std::string line;
        std::smatch m;
        while (std::getline(in, line))
            if (std::regex_search(line, m, include) && m[1] != folder)
                uses[folder].insert(m[1]);
    }
    REQUIRE(uses.size() >= 8);
    // Depth-first search for a back edge; the path found is the message.
    std::map<std::string, int> state; // 0 new, 1 on the path, 2 done
    std::vector<std::string> path;
    std::string cycle;
    const std::function<void(const std::string&)> visit = [&](const std::string& f) {
        state[f] = 1;
        path.push_back(f);
        for (const auto& g : uses[f]) {
            if (!cycle.empty())
                break;
            if (state[g] == 1) {
                for (auto it = std::find(path.begin(), path.end(), g); it != path.end(); ++it)
                    cycle += *it + " → ";
                cycle += g;
            } else if (state[g] == 0) {
                visit(g);
            }
        }
        path.pop_back();
        state[f] = 2;
    };
    for (const auto& [folder, _] : uses)
        if (state[folder] == 0 && cycle.empty())
            visit(folder);
    INFO("cycle: " << cycle);
    CHECK(cycle.empty());
}
