// Every bad input under tests/bad_input/ must give exactly one located error line, exit code 1 and no CSV.
// Each case folder is a copy of tests/bad_input/baseline/ with exactly one thing wrong (see its README.md).
#include "test_kit.h"

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct BadInput {
    const char* folder;    // under tests/bad_input/
    const char* run;       // the script given to `kestrel run`, in the folder
    const char* file;      // the file the message must name, in the folder
    int line;              // the line it must give; 0: none (the file cannot be opened)
    const char* message;   // a part of the message
};

// clang-format off
const BadInput k_cases[] = {
    {"missing_file", "script.xml", "script.xml", 0, "cannot open file: no such file"},
    {"malformed_xml", "script.xml", "script.xml", 7, "malformed XML: XML_ERROR_MISMATCHED_ELEMENT"},
    {"malformed_aircraft_xml", "script.xml", "aircraft.xml", 6, "malformed XML: XML_ERROR_PARSING_ATTRIBUTE"},
    {"wrong_root_element", "script.xml", "script.xml", 3, "<scenario name=\"bad-input baseline\">: root element must be <script>"},
    {"aircraft_wrong_root", "script.xml", "aircraft.xml", 3, "<vehicle name=\"bad-input baseline\">: root element must be <aircraft>"},
    {"unknown_element", "script.xml", "script.xml", 10, "<initial>: unknown element <altitude>; expected one of"},
    {"unknown_attribute", "script.xml", "script.xml", 15, "<run>: unknown attribute 'dt'"},
    {"duplicate_element", "script.xml", "script.xml", 11, "<height>: <height> may appear only once here"},
    {"missing_required_element", "script.xml", "aircraft.xml", 5, "<mass>: missing required element <total>"},
    {"missing_run", "script.xml", "script.xml", 3, "missing required element <run>"},
    {"missing_required_attribute", "script.xml", "script.xml", 4, "<aircraft>: missing required attribute 'file'"},
    {"missing_aircraft_file", "script.xml", "script.xml", 4, "aircraft.xml' does not exist"},
    {"non_numeric_value", "script.xml", "script.xml", 10, "<height>: 'five thousand' is not a number"},
    {"missing_unit", "script.xml", "script.xml", 10, "<height>: missing unit"},
    {"unknown_unit", "script.xml", "script.xml", 10, "unknown unit 'fet'"},
    {"wrong_dimension_unit", "script.xml", "script.xml", 10, "unit 'kg' is a unit of mass; expected a unit of length"},
    {"wrong_dimension_attribute", "script.xml", "script.xml", 16, "attribute 'time' = '0.5 m' is a length; expected a time"},
    {"offset_unit_in_compound", "script.xml", "script.xml", 21, "'degC' has an offset and may only be used alone"},
    {"column_unit_wrong_dimension", "script.xml", "script.xml", 21, "unit 's' is a unit of time but signal 'position/height' is a length"},
    {"vector_wrong_count", "script.xml", "script.xml", 11, "<velocity>: expected 3 numbers, got 2"},
    {"bad_choice", "script.xml", "script.xml", 5, "<planet>: attribute 'model' is 'mars'"},
    {"non_monotonic_breakpoints", "script.xml", "aircraft.xml", 26, "<breakpoints>: breakpoint 2 (0.5) is not greater than breakpoint 1 (1)"},
    {"ragged_2d_table", "script.xml", "aircraft.xml", 36, "ragged table: this row has 1 values, expected 2"},
    {"table_row_count", "script.xml", "aircraft.xml", 34, "expected 3 rows of values"},
    {"empty_coefficient_table", "script.xml", "aircraft.xml", 27, "<values>: empty table"},
    {"empty_coefficient", "script.xml", "aircraft.xml", 30, "<lift>: empty coefficient"},
    {"unknown_coefficient_term", "script.xml", "aircraft.xml", 24, "unknown coefficient term <linear>"},
    {"unknown_breakpoint_signal", "script.xml", "aircraft.xml", 26, "unknown signal 'aero/mach'"},
    {"breakpoint_unit_wrong_dimension", "script.xml", "aircraft.xml", 32, "unit 'ft' is a unit of length; expected a unit of angle"},
    {"moment_without_chord", "script.xml", "aircraft.xml", 40, "a <pitch> coefficient needs a positive <chord>"},
    {"unknown_component", "script.xml", "aircraft.xml", 46, "unknown component <engine>"},
    {"input_redefines_core_signal", "script.xml", "aircraft.xml", 17, "signal 'position/height' is defined twice"},
    {"negative_mass", "script.xml", "aircraft.xml", 6, "<total>: mass must be positive"},
    {"zero_mass", "script.xml", "aircraft.xml", 6, "<total>: mass must be positive"},
    {"inertia_not_positive_definite", "script.xml", "aircraft.xml", 8, "inertia tensor is not positive definite"},
    {"inertia_triangle_inequality", "script.xml", "aircraft.xml", 8, "inertia breaks the triangle inequality"},
    {"step_zero", "script.xml", "script.xml", 15, "<run>: step must be positive"},
    {"step_negative", "script.xml", "script.xml", 15, "<run>: step must be positive"},
    {"end_before_start", "script.xml", "script.xml", 15, "<run>: end (1 s) must come after the start"},
    {"end_not_whole_steps", "script.xml", "script.xml", 15, "is not a whole number of steps"},
    {"empty_file", "script.xml", "script.xml", 1, "malformed XML: XML_ERROR_EMPTY_DOCUMENT"},
    {"aircraft_path_is_folder", "script.xml", "script.xml", 4, "<aircraft>: aircraft file"},
    {"aircraft_path_too_long", "script.xml", "script.xml", 4, "<aircraft>: cannot resolve the aircraft file"},
    {"body_force_in_wind_axes", "script.xml", "aircraft.xml", 30, "<z>: <z> belongs to axes=\"body\""},
    {"duplicate_component_name", "script.xml", "aircraft.xml", 46, "a component named 'body' already exists"},
    {"output_same_file_dot", "script.xml", "script.xml", 24, "two outputs write 'out.csv'"},
    {"output_partial_name_clash", "script.xml", "script.xml", 24, "may not end in .partial.csv"},
    {"end_too_far", "script.xml", "script.xml", 15, "<run>: the run from start to end is 1e+32 steps"},
    {"step_too_small", "script.xml", "script.xml", 15, "<run>: the run from start to end is 1e+300 steps"},
    {"output_period_huge", "script.xml", "script.xml", 19, "the output period is 1e+32 steps"},
    {"second_root_element", "script.xml", "script.xml", 25, "<output>: a second top-level element after </script>"},
    {"event_after_end", "script.xml", "script.xml", 16, "event time 5 s lies outside the run"},
    {"text_in_element", "script.xml", "script.xml", 15, "<run>: unexpected text '100'"},
    {"duplicate_header", "script.xml", "script.xml", 22, "header 'height_ft' is used by another column"},
    {"empty_header", "script.xml", "script.xml", 22, "<column>: empty header"},
    {"height_below_limit", "script.xml", "script.xml", 10, "height must be at least -10 km"},
    {"longitude_out_of_range", "script.xml", "script.xml", 9, "longitude must lie within"},
    {"latitude_over_90", "script.xml", "script.xml", 8, "<latitude>: latitude must lie within"},
    {"velocity_and_airspeed", "script.xml", "script.xml", 7, "give either <velocity>"},
    {"unknown_signal_in_output", "script.xml", "script.xml", 21, "<column>: unknown signal 'position/altitude'"},
    {"unknown_signal_in_event", "script.xml", "script.xml", 17, "<set>: unknown signal 'controls/elevater'"},
    {"set_computed_signal", "script.xml", "script.xml", 17, "signal 'position/height' is computed by the engine and cannot be set"},
    {"event_value_wrong_dimension", "script.xml", "script.xml", 17, "attribute 'value' = '-2 m' is a length; expected a"},
    {"unknown_event_action", "script.xml", "script.xml", 17, "unknown action <hold>"},
    {"event_without_action", "script.xml", "script.xml", 16, "an <event> needs at least one action"},
    {"ramp_zero_duration", "script.xml", "script.xml", 17, "<ramp>: a ramp's duration must be positive"},
    {"output_rate_not_whole_steps", "script.xml", "script.xml", 19, "the output period (0.333333 s) is not a whole number of steps"},
    {"output_rate_zero", "script.xml", "script.xml", 19, "rate must be positive"},
    {"output_rate_and_period", "script.xml", "script.xml", 19, "give either rate or period, not both"},
    {"output_path_dotdot", "script.xml", "script.xml", 19, "output file '../escape.csv' must be a relative path"},
    {"output_path_absolute", "script.xml", "script.xml", 19, "must be a relative path inside the output folder"},
    {"output_not_csv", "script.xml", "script.xml", 19, "output file 'out.txt' must end in .csv"},
    {"output_without_columns", "script.xml", "script.xml", 19, "an <output> needs at least one <column"},
    {"header_with_comma", "script.xml", "script.xml", 21, "header 'height, ft' may not contain a comma"},
    {"duplicate_output_file", "script.xml", "script.xml", 24, "two outputs write 'out.csv'"},
    {"condition_nested_too_deep", "script.xml", "script.xml", 16, "<event name=\"elevator\">: in condition '((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((…': parentheses and 'not' nested more than 100 levels deep (the limit), at character 101"},
    {"xml_nested_too_deep", "script.xml", "aircraft.xml", 4, "malformed XML: XML_ELEMENT_DEPTH_EXCEEDED: elements nested more than 98 levels deep"},
    {"area_overflows_in_si", "script.xml", "aircraft.xml", 20, "<reference_area>: '1e303 km2' is out of range once converted to SI (m^2)"},
    {"mass_overflows_in_si", "script.xml", "aircraft.xml", 6, "<total>: '1e308 slug' is out of range once converted to SI (kg)"},
    {"mass_too_small", "script.xml", "aircraft.xml", 6, "<total>: mass must lie within 1e-06 … 1e+12 kg, got 1e-300 kg"},
    {"inertia_too_small", "script.xml", "aircraft.xml", 8, "<inertia>: inertia out of range: principal moments 1e-300"},
    {"elevation_overflows_in_si", "script.xml", "script.xml", 6, "<ground>: attribute 'elevation': '1e306 km' is out of range once converted to SI (m)"},
    {"elevation_too_high", "script.xml", "script.xml", 6, "<ground>: elevation must lie within -10 km … 1000 km"},
    {"text_after_child", "script.xml", "script.xml", 13, "<initial>: unexpected text 'stray': this element takes no text"},
    {"input_name_empty_part", "script.xml", "aircraft.xml", 16, "signal name 'controls//elevator' is not valid"},
    {"vector_mixed_separators", "script.xml", "script.xml", 11, "<velocity>: a space between '0' and '0' where the numbers before are separated by commas"},
    {"utf16_file", "script.xml", "script.xml", 1, "malformed XML: the file is UTF-16 (little-endian) by its byte-order mark"},
    {"nul_byte", "script.xml", "script.xml", 10, "malformed XML: a NUL byte at column 25"},
};
// clang-format on


// Runs `kestrel run SCRIPT --out WORK/out`, with stdout and stderr in WORK; returns the exit code or -1.
int run_cli(const fs::path& script, const fs::path& work)
{
    const std::string command = std::string("\"") + KESTREL_CLI + "\" run \"" + script.string() + "\" --out \"" +
                                (work / "out").string() + "\" > \"" + (work / "stdout.txt").string() + "\" 2> \"" +
                                (work / "stderr.txt").string() + "\"";
    const int status = std::system(command.c_str());
    return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Every .csv (including a .partial.csv) anywhere under dir.
std::vector<std::string> csv_files(const fs::path& dir)
{
    std::vector<std::string> out;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec))
        if (it->path().extension() == ".csv")
            out.push_back(it->path().string());
    return out;
}

} // namespace

TEST_CASE("every bad input file gives one located error and no output", "[bad-input]")
{
    const fs::path root = fs::weakly_canonical(fs::path(KESTREL_SOURCE_DIR) / "tests" / "bad_input");
    const kestrel::test::TempDir temp("bad-input");

    SECTION("baseline: the good pair every case is made from runs")
    {
        const fs::path work = temp.path / "baseline";
        fs::create_directories(work);
        const int code = run_cli(root / "baseline" / "script.xml", work);
        INFO("stderr: " << kestrel::test::read_file(work / "stderr.txt"));
        REQUIRE(code == 0);
        CHECK(fs::is_regular_file(work / "out" / "out.csv"));
    }

    for (const BadInput& c : k_cases) {
        DYNAMIC_SECTION(c.folder)
        {
            const fs::path dir = root / c.folder;
            REQUIRE(fs::is_directory(dir));
            const fs::path work = temp.path / c.folder;
            fs::create_directories(work);

            const int code = run_cli(dir / c.run, work);
            const std::string err = kestrel::test::read_file(work / "stderr.txt");
            INFO("case " << c.folder << "\nstderr:\n" << err);
            CHECK(code == 1);
            CHECK(kestrel::test::read_file(work / "stdout.txt").empty());

            // Exactly one line, ending in a newline.
            REQUIRE(!err.empty());
            CHECK(err.back() == '\n');
            CHECK(std::count(err.begin(), err.end(), '\n') == 1);
            const std::string line = err.substr(0, err.find('\n'));

            // ^FILE:LINE: error: (only a file that cannot be opened has no line)
            std::string prefix = (dir / c.file).string();
            if (c.line > 0)
                prefix.append(":").append(std::to_string(c.line));
            prefix.append(": error: ");
            CHECK(line.rfind(prefix, 0) == 0);
            // After the prefix comes the element, unless the file has none to name.
            const bool file_level = c.line == 0 || std::string(c.message).rfind("malformed XML", 0) == 0;
            if (!file_level && line.rfind(prefix, 0) == 0)
                CHECK(line.compare(prefix.size(), 1, "<") == 0);
            CHECK(line.find(c.message) != std::string::npos);

            const auto csvs = csv_files(work);
            INFO("csv files: " << csvs.size() << (csvs.empty() ? "" : " first: " + csvs.front()));
            CHECK(csvs.empty());
        }
    }
}
