// kestrel run --save-at and --resume through the command line: a checkpoint names its script so that a
// resume from any folder finds it, and a checkpoint path that is the script, its aircraft or one of the
// run's outputs is refused before the run starts (exit 2), however the path is spelled.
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

std::string q(const fs::path& p) { return "\"" + p.string() + "\""; }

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

TEST_CASE("kestrel run --save-at refuses, before the run, a path that is the script, its aircraft or an output", "[checkpoint]")
{
    TempDir dir("checkpoint-clobber");
    const fs::path script = flight(dir);
    const fs::path aircraft = dir.path / "flight" / "aircraft.xml";
    const std::string aircraft_text = test::read_file(aircraft), script_text = test::read_file(script);
    fs::create_directories(dir.path / "flight" / "sub");
    fs::create_symlink(aircraft, dir.path / "link.xml");
    fs::create_directories(dir.path / "real-out");
    fs::create_directory_symlink(dir.path / "real-out", dir.path / "out-link");

    struct Case {
        std::string save, out, taken;
    };
    const fs::path& d = dir.path;
    for (const Case& c : {
             Case{script.string(), "o", "that is the script " + script.string()},
             Case{(d / "flight" / "sub" / ".." / "aircraft.xml").string(), "o", "that is the aircraft"},
             Case{(d / "link.xml").string(), "o", "that is the aircraft"},
             Case{"o/out.csv", "o", "that is the output o/out.csv"},
             Case{"o/../o/out.partial.csv", "o", "that is the partial output o/out.partial.csv"},
             Case{(d / "out-link" / "out.csv").string(), (d / "real-out").string(), "that is the output"},
             Case{(d / "flight").string(), "o", "that is a folder"},
         }) {
        INFO(c.save);
        CHECK(kestrel_in(d, "run " + q(script) + " --out " + q(c.out) + " --save-at 1 " + q(c.save)) == 2);
        const std::string err = test::read_file(d / "err.txt");
        CHECK_THAT(err, Catch::Contains("kestrel run: --save-at 1 " + c.save + ": " + c.taken));
        CHECK_THAT(err, Catch::Contains("the checkpoint would overwrite it"));
        CHECK(!fs::exists(d / "o"));
        CHECK(fs::is_empty(d / "real-out"));
        CHECK(test::read_file(aircraft) == aircraft_text);
        CHECK(test::read_file(script) == script_text);
    }
    // Beside them all is fine.
    CHECK(kestrel_in(d, "run " + q(script) + " --out o --save-at 1 " + q(d / "flight" / "sub" / "save.kcp")) == 0);
    CHECK(fs::exists(d / "flight" / "sub" / "save.kcp"));
}
