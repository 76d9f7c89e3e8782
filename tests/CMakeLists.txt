find_package(Catch2 2 REQUIRED)
find_package(Threads REQUIRED)
include(Catch)

# support/: the one test kit (temporary folders, aircraft from text, load errors) the unit tests share.
# The compare command's argument parsing lives with the command line; its tests call it directly.
file(GLOB KESTREL_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(kestrel_tests ${KESTREL_UNIT_SOURCES} ${CMAKE_SOURCE_DIR}/tools/cli/compare_args.cpp
               ${CMAKE_SOURCE_DIR}/tools/cli/cli_args.cpp)
target_include_directories(kestrel_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support ${CMAKE_SOURCE_DIR}/tools/cli)
target_link_libraries(kestrel_tests PRIVATE kestrel_engine Catch2::Catch2 Threads::Threads)
target_compile_definitions(kestrel_tests PRIVATE
  KESTREL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  KESTREL_DEFAULT_REFERENCE_DIR="${KESTREL_DEFAULT_REFERENCE_DIR}"
  KESTREL_CLI="$<TARGET_FILE:kestrel>")
add_dependencies(kestrel_tests kestrel)
# A semicolon in a test name splits it in two for ctest, and each half would pass without running:
# discovery fails on a name that matches no test.
if(KESTREL_TSAN)
  # The thread tests alone, for the ThreadSanitizer pass of tools/test: a much smaller build.
  add_executable(kestrel_thread_tests ${CMAKE_CURRENT_SOURCE_DIR}/unit/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/unit/threads_test.cpp
                 ${CMAKE_CURRENT_SOURCE_DIR}/unit/batch_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/test_kit.cpp)
  target_include_directories(kestrel_thread_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(kestrel_thread_tests PRIVATE kestrel_engine Catch2::Catch2 Threads::Threads)
  target_compile_definitions(kestrel_thread_tests PRIVATE
    KESTREL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    KESTREL_DEFAULT_REFERENCE_DIR="${KESTREL_DEFAULT_REFERENCE_DIR}")
endif()
# Discovery runs the tests binary at build time; a ThreadSanitizer binary may need ASLR off to start
# (tools/test handles that), and tools/test runs its thread tests directly rather than through ctest.
if(NOT KESTREL_TSAN)
  catch_discover_tests(kestrel_tests EXTRA_ARGS -w NoTests PROPERTIES SKIP_REGULAR_EXPRESSION "KESTREL-SKIP")
endif()

# End to end: each NASA check case through the command line, against sims 04 and 06.
set(KESTREL_NASA_TITLES
  "dropped sphere without drag" "tumbling brick without damping" "tumbling brick with damping"
  "sphere over a non-rotating round Earth" "sphere over a rotating round Earth" "sphere over the rotating WGS-84 Earth")
foreach(n RANGE 1 6)
  math(EXPR i "${n} - 1")
  list(GET KESTREL_NASA_TITLES ${i} title)
  set(name "NASA check case ${n} (${title}) matches sims 04 and 06")
  add_test(NAME "${name}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/nasa_case.sh $<TARGET_FILE:kestrel> ${CMAKE_SOURCE_DIR} ${n}
                   ${KESTREL_DEFAULT_REFERENCE_DIR})
  set_tests_properties("${name}" PROPERTIES SKIP_REGULAR_EXPRESSION "KESTREL-SKIP")
endforeach()

add_test(NAME "kestrel run with no script flies the bundled default (the C172 takeoff) and writes out/"
         COMMAND bash -c "rm -rf out && \"$<TARGET_FILE:kestrel>\" run && test -s out/c172_takeoff.csv"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# End to end: every C172 script flies through the command line to its end.
foreach(script takeoff climb cruise stall_flaps_up stall_flaps_full glide landing)
  add_test(NAME "the C172 script ${script}.xml flies to its end through kestrel run"
           COMMAND bash -c "out=$(mktemp -d) && \"$<TARGET_FILE:kestrel>\" run \"${CMAKE_SOURCE_DIR}/scripts/c172/${script}.xml\" --out \"$out\" && test -s \"$out\"/c172_${script}.csv; rc=$?; rm -rf \"$out\"; exit $rc")
endforeach()

# The benchmarks, each briefly, to prove they run (no timing is asserted).
add_test(NAME "every benchmark runs"
         COMMAND $<TARGET_FILE:kestrel_bench> --benchmark_min_time=0.01)

# The instruction counter behind the budgets of tools/bench/README.md, on a few steps (valgrind cannot run a sanitized
# binary; without valgrind the test reports itself skipped).
if(NOT KESTREL_SANITIZE)
  set(name "tools/bench/count_instructions prints each case's instructions per step and its budget")
  add_test(NAME "${name}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/count_instructions.sh ${CMAKE_SOURCE_DIR}
                   $<TARGET_FILE:kestrel_step_probe>)
  set_tests_properties("${name}" PROPERTIES SKIP_REGULAR_EXPRESSION "KESTREL-SKIP")
endif()

# The README's embedding example, compiled and run as it stands.
add_executable(kestrel_embed_example ${CMAKE_CURRENT_SOURCE_DIR}/examples/embed.cpp)
target_link_libraries(kestrel_embed_example PRIVATE kestrel_engine)
add_test(NAME "the README's embedding example compiles and flies the sphere"
         COMMAND kestrel_embed_example ${CMAKE_SOURCE_DIR}/aircraft/nasa/sphere.xml)
set_tests_properties("the README's embedding example compiles and flies the sphere" PROPERTIES
                     PASS_REGULAR_EXPRESSION "t = 10.00 s  height [0-9.]+ m")
add_test(NAME "the README shows the embedding example exactly as compiled"
         COMMAND bash -c "awk '/^<!-- embed.cpp -->/{f=1;next} f&&/^```cpp/{next} f&&/^```/{exit} f' \"${CMAKE_SOURCE_DIR}/README.md\" | diff - \"${CMAKE_CURRENT_SOURCE_DIR}/examples/embed.cpp\"")

# Save and resume through the command line: the resumed output is the uninterrupted one, byte for byte.
add_test(NAME "kestrel run --save-at then --resume writes the uninterrupted C172 takeoff output byte for byte"
         COMMAND bash -c "d=$(mktemp -d) && \"$<TARGET_FILE:kestrel>\" run \"${CMAKE_SOURCE_DIR}/scripts/c172/takeoff.xml\" --out \"$d/a\" --save-at 17.5 \"$d/save.kcp\" && \"$<TARGET_FILE:kestrel>\" run --resume \"$d/save.kcp\" --out \"$d/b\" && cmp \"$d/a/c172_takeoff.csv\" \"$d/b/c172_takeoff.csv\"; rc=$?; rm -rf \"$d\"; exit $rc")

# engine/README.md's walkthrough, "Adding a component", shows the drag chute's code as it builds.
foreach(shown engine/components/aero/drag_chute.cpp tests/unit/drag_chute_test.cpp)
  add_test(NAME "engine/README.md shows ${shown} exactly as compiled"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/page_shows.sh ${CMAKE_SOURCE_DIR}/engine/README.md ${shown}
                   ${CMAKE_SOURCE_DIR}/${shown})
endforeach()
add_test(NAME "engine/README.md shows the drag chute's registration line as builtin.cpp has it"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/page_shows.sh --line ${CMAKE_SOURCE_DIR}/engine/README.md
                 "engine/components/builtin.cpp line" ${CMAKE_SOURCE_DIR}/engine/components/builtin.cpp)

# kestrel report in a browser: NASA case 1 against a perturbed copy, each plot drawn in headless Chromium.
set(name "kestrel report of NASA case 1 against a perturbed copy draws every plot in headless Chromium")
add_test(NAME "${name}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/report_screenshot.sh $<TARGET_FILE:kestrel> ${CMAKE_SOURCE_DIR})
set_tests_properties("${name}" PROPERTIES SKIP_REGULAR_EXPRESSION "KESTREL-SKIP" TIMEOUT 60)
set(name "kestrel plot writes a report image as PNG through rsvg-convert and as standalone SVG")
add_test(NAME "${name}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/plot_png.sh $<TARGET_FILE:kestrel>)
set_tests_properties("${name}" PROPERTIES SKIP_REGULAR_EXPRESSION "KESTREL-SKIP")

# kestrel batch through the command line: the bundled sweep, its flights again by kestrel run --set,
# shards merged, bad shards, Ctrl-C.
add_test(NAME "kestrel batch flies the C172 takeoff sweep like kestrel run --set, merges shards and stops on Ctrl-C"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/batch_cli.sh $<TARGET_FILE:kestrel> ${CMAKE_SOURCE_DIR})
# tools/kestrel runs bootstrap exactly when an input of the build changed (on a fake tree).
add_test(NAME "tools/kestrel rebuilds when a source is touched, added or deleted, and only then"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/kestrel_wrapper.sh ${CMAKE_SOURCE_DIR})

# tools/bench/cli_overhead, what tools/kestrel adds on an up-to-date build, prints its row (no time is
# asserted). In the Release build's suite alone: the wrapper runs build/, whichever build the suite is of.
if(NOT KESTREL_SANITIZE)
  set(name "tools/bench/cli_overhead prints what tools/kestrel adds to a command")
  add_test(NAME "${name}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cli_overhead.sh ${CMAKE_SOURCE_DIR})
  set_tests_properties("${name}" PROPERTIES SKIP_REGULAR_EXPRESSION "KESTREL-SKIP")
endif()

# A one-node Slurm cluster on localhost (tests/e2e/slurm_cluster.sh; skipped without slurm-wlm and munge,
# except under CI=true). One cluster at a time: the tests share the slurm lock. It tests the cluster, not
# the engine, so it runs in the Release build's suite alone.
if(NOT KESTREL_SANITIZE)
  set(name "a 4-task Slurm array flies the same script four times identically")
  add_test(NAME "${name}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/slurm_array_run.sh $<TARGET_FILE:kestrel> ${CMAKE_SOURCE_DIR})
  set_tests_properties("${name}" PROPERTIES SKIP_REGULAR_EXPRESSION "KESTREL-SKIP" RESOURCE_LOCK slurm TIMEOUT 300)
endif()
if(NOT KESTREL_SANITIZE)
  set(name "a sweep as a 4-task Slurm job array, merged, equals one kestrel batch of it")
  add_test(NAME "${name}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/slurm_batch.sh $<TARGET_FILE:kestrel> ${CMAKE_SOURCE_DIR})
  set_tests_properties("${name}" PROPERTIES SKIP_REGULAR_EXPRESSION "KESTREL-SKIP" RESOURCE_LOCK slurm TIMEOUT 300)
endif()
# kestrel validate: the bundled files are valid; a bad one gives its located error, a verdict and exit 1.
add_test(NAME "kestrel validate passes every bundled aircraft and script"
         COMMAND bash -c "\"$<TARGET_FILE:kestrel>\" validate \"${CMAKE_SOURCE_DIR}\"/aircraft/*/*.xml \"${CMAKE_SOURCE_DIR}\"/scripts/*/*.xml")
add_test(NAME "kestrel validate on a bad aircraft shows the located error and exits 1"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/validate_bad_file.sh $<TARGET_FILE:kestrel>
                 ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/unknown_component)
add_test(NAME "kestrel validate with no file is a usage error"
         COMMAND bash -c "\"$<TARGET_FILE:kestrel>\" validate; test $? -eq 2")

# kestrel run's output folder under another run, planted links, a full disk, signals, a full stdout.
add_test(NAME "kestrel run keeps its outputs its own and whole: held folder, two runs, links, full disk, signals"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/run_outputs.sh $<TARGET_FILE:kestrel> ${CMAKE_SOURCE_DIR})
