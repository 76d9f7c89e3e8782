// kestrel run --save-at and --resume through the command line: a checkpoint names its script so that a
// resume from any folder finds it.
#include <catch2/catch.hpp>

#include "script/checkpoint.h"
#include "test_kit.h"

#include <sys/wait.h>

#include <cstdlib>

using namespace kestrel;
using kestrel::test::TempDir;
namespace fs = std::filesystem;

namespace {

// Runs `kestrel ARGS` in the folder `cwd`; its standard error goes to cwd/err.txt. Returns the exit status.
int kestrel_in(const fs::path& cwd, const std::string& args)
{
    const std::string cmd = "cd \"" + cwd.string() + "\" && \"" + KESTREL_CLI + "\" " + args + " >/dev/null 2>err.txt";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A falling sphere's script and aircraft in dir/flight.
fs::path flight(const TempDir& dir)
{
    dir.write("flight/aircraft.xml", test::aircraft_xml({.name = "ball"}));
    return dir.write("flight/script.xml", R"x(<?xml version="1.0"?>
<script name="ball">
  <aircraft file="aircraft.xml"/>
  <planet model="sphere" gravity="central" rotating="false"/>
  <initial><height unit="m">1000</height></initial>
  <run step="0.01 s" end="2 s"/>
  <output file="out.csv"><column signal="time" header="t"/><column signal="position/height" header="h"/></output>
</script>
)x");
}

} // namespace

TEST_CASE("a checkpoint saved from one folder resumes from another: it names its script absolutely", "[checkpoint]")
{
    TempDir dir("checkpoint-folders");
    const fs::path script = flight(dir);
    fs::create_directories(dir.path / "a");
    fs::create_directories(dir.path / "b" / "c");
    // The script is given relative to the folder the run is started in.
    REQUIRE(kestrel_in(dir.path / "a", "run ../flight/script.xml --out out --save-at 0.75 ../save.kcp") == 0);
    CHECK(fs::equivalent(checkpoint_script(dir.path / "save.kcp"), script));
    CHECK(checkpoint_script(dir.path / "save.kcp").is_absolute());
    const int resumed = kestrel_in(dir.path / "b" / "c", "run --resume ../../save.kcp --out out");
    INFO(test::read_file(dir.path / "b" / "c" / "err.txt"));
    REQUIRE(resumed == 0);
    const std::string whole = test::read_file(dir.path / "a" / "out" / "out.csv");
    CHECK(whole.size() > 1000);
    CHECK(test::read_file(dir.path / "b" / "c" / "out" / "out.csv") == whole);

    // A script moved since is asked for, at the checkpoint's script record.
    fs::rename(dir.path / "flight", dir.path / "moved");
    CHECK(kestrel_in(dir.path / "b", "run --resume ../save.kcp --out out") == 1);
    CHECK_THAT(test::read_file(dir.path / "b" / "err.txt"),
               Catch::Contains("save.kcp:2: error: script: the script it was saved from, " + script.string() +
                               ", is not there (moved?); give it: kestrel run SCRIPT --resume FILE"));
    CHECK(kestrel_in(dir.path / "b", "run ../moved/script.xml --resume ../save.kcp --out out") == 0);
    CHECK(test::read_file(dir.path / "b" / "out" / "out.csv") == whole);
}
