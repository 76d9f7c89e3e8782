// A component states the largest step its equations are stable at (BuildContext::limit_step); a script
// whose step is above the aircraft's smallest is warned at its <run>, located.
#include <catch2/catch.hpp>

#include "model/vehicle.h"
#include "reference_data.h"
#include "script/scenario.h"
#include "test_kit.h"

#include <string>

using namespace kestrel;

TEST_CASE("the C172's wheels limit its step, and a script above the limit is warned at its <run>", "[step-limit]")
{
    const auto c172 = load_vehicle(test::source_dir() / "aircraft/c172/c172.xml");
    // schemas/wheel.md: the linearised RK4 limit of the C172's gear on a 1000 kg box is 0.057 s.
    CHECK(c172->max_step > 0.02);
    CHECK(c172->max_step < 0.2);
    CHECK(c172->max_step_reason.find("wheel '") == 0);

    std::string script = test::read_file(test::source_dir() / "scripts/c172/takeoff.xml");
    const std::string relative = "file=\"../../aircraft/c172/c172.xml\"";
    const auto named = script.find(relative);
    REQUIRE(named != std::string::npos);
    script.replace(named, relative.size(),
                   "file=\"" + (test::source_dir() / "aircraft/c172/c172.xml").string() + "\"");
    const test::TempDir dir("step-limit");
    for (const auto& n : load_scenario(dir.write("fine.xml", script)).notes)
        CHECK(n.find("warning") == std::string::npos);

    const auto at = script.find("<run step=\"0.005 s\"");
    REQUIRE(at != std::string::npos);
    script.replace(at, 19, "<run step=\"0.1 s\"");
    const Scenario coarse = load_scenario(dir.write("coarse.xml", script));
    std::string warning;
    for (const auto& n : coarse.notes)
        if (n.find("warning") != std::string::npos)
            warning = n;
    INFO(warning);
    CHECK(warning.find("coarse.xml:" + std::to_string(test::line_of(script, "<run step")) + ": warning: ") !=
          std::string::npos);
    CHECK(warning.find("<run>: the step, 0.1 s, is above the largest stable step of this aircraft") != std::string::npos);
    CHECK(warning.find("wheel '") != std::string::npos);
}
