include(GoogleTest)

file(GLOB FASTRT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(fastrt_tests ${FASTRT_TEST_SOURCES})
target_link_libraries(fastrt_tests PRIVATE fastrt_app fastrt_protocol fastrt_common fastrt_movie_schedule GTest::gtest_main nlohmann_json::nlohmann_json
                                           fastrt_warnings fastrt_opt)
target_compile_definitions(fastrt_tests PRIVATE
  FASTRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FASTRT_BINARY="$<TARGET_FILE:fastrt>")
add_dependencies(fastrt_tests fastrt)
gtest_discover_tests(fastrt_tests DISCOVERY_TIMEOUT 60)

# The threaded renderer and CLI tests alone, for scripts/sanitizers.sh's ThreadSanitizer step,
# which would otherwise compile every test file to run these two.
add_executable(fastrt_threaded_tests EXCLUDE_FROM_ALL cli_test.cpp renderer_test.cpp)
target_link_libraries(fastrt_threaded_tests PRIVATE fastrt_app fastrt_protocol fastrt_common
                                                    GTest::gtest_main fastrt_warnings fastrt_opt)
target_compile_definitions(fastrt_threaded_tests PRIVATE
  FASTRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FASTRT_BINARY="$<TARGET_FILE:fastrt>")
add_dependencies(fastrt_threaded_tests fastrt)

# fastrt-mpi through real mpirun (skipped in builds without MPI).
if(TARGET fastrt-mpi)
  find_package(Python3 COMPONENTS Interpreter QUIET)
  if(Python3_Interpreter_FOUND)
    foreach(case bits bad_scene sigterm_resume sigusr1_resume worker_first_resume
                 master_only_resume unanswered_stop kill_worker_resume
                 kill_master_resume foreign_checkpoint binding_warning chunked_broadcast
                 straggler mpirun_sigterm_exit stop_while_loading disk_full
                 timeline)
      add_test(NAME mpi.${case}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_integration.py
                       --build ${PROJECT_BINARY_DIR} ${case})
      # These start several ranks each: run them one at a time.
      set_tests_properties(mpi.${case} PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
    endforeach()
  endif()
endif()

# Movies in one job (issue 21): fastrt, and fastrt-mpi where it is built (the script runs
# both; each frame's PNG against a single-frame render).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND AND TARGET fastrt-mpi)
  foreach(case bits stats skip_existing bad_frame cli_errors stop_resume stop_resume_local
               progress)
    add_test(NAME movie.${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/movie/movie_integration.py
                     --build ${PROJECT_BINARY_DIR} ${case})
    set_tests_properties(movie.${case} PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
  endforeach()
endif()

# fastrt against tachyon-nox on every example scene of Debian's tachyon-doc that tachyon-nox
# renders (skipped, exit 77, where tachyon-bin-nox or tachyon-doc is missing): PSNR at 256x256
# with each file's own settings and no flags, and with both programs at 64 samples a pixel,
# each against a floor 3 dB under what was measured (tests/scenes/tachyon_examples.floors;
# docs/tachyon.md has the table).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  # Plain progress lines where stderr is a file (a job log): their form, their pace, -q, and
  # fastrt-mpi's rank 0 where it is built.
  add_test(NAME progress.log_lines
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/progress/progress_log.py
                   --build ${PROJECT_BINARY_DIR})
  set_tests_properties(progress.log_lines PROPERTIES TIMEOUT 120)
  add_test(NAME tachyon.compare_with_tachyon_nox
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/tachyon_compare.py
                   --build ${PROJECT_BINARY_DIR} --out ${PROJECT_BINARY_DIR}/tachyon_compare
                   --size 256 --floors ${PROJECT_SOURCE_DIR}/tests/scenes/tachyon_examples.floors)
  set_tests_properties(tachyon.compare_with_tachyon_nox
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE)
  # Scenes of our own for each Tachyon/VMD feature (tests/scenes/tachyon_features/, each with
  # its PSNR floor in its first line), and their fastrt-JSON siblings, against tachyon-nox.
  add_test(NAME tachyon.features
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/tachyon_features.py
                   --build ${PROJECT_BINARY_DIR} --out ${PROJECT_BINARY_DIR}/tachyon_features)
  set_tests_properties(tachyon.features
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
  # The stiff scenes as Tachyon files moved 1e5, 1e6 and 1e7 from the origin by inexact offsets:
  # fastrt's image at 1e5 and 1e6 at least 46 dB against its untranslated image, beside
  # tachyon-nox's figures (docs/robustness.md, "Far from the origin"; skipped without it).
  add_test(NAME stiff.translated
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/stiff_translated.py
                   --build ${PROJECT_BINARY_DIR} --out ${PROJECT_BINARY_DIR}/stiff_translated)
  set_tests_properties(stiff.translated PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # The real VMD exports of ../shared/vmd-real/ (kept outside the repository: skipped where the
  # folder is absent, as on CI), with their floors a few dB under what was measured.
  add_test(NAME tachyon.vmd_real
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/vmd_real.py
                   --build ${PROJECT_BINARY_DIR} --out ${PROJECT_BINARY_DIR}/vmd_real
                   --min-psnr Cluster_vmdscene=35 cubeVis_vmdscene=60)
  set_tests_properties(tachyon.vmd_real
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
endif()

# The sources stay clang-format clean (.clang-format at the top).
find_program(FASTRT_CLANG_FORMAT NAMES clang-format clang-format-14)
if(FASTRT_CLANG_FORMAT)
  file(GLOB_RECURSE FASTRT_FORMATTED_SOURCES CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/src/*.h ${PROJECT_SOURCE_DIR}/src/*.cpp
       ${PROJECT_SOURCE_DIR}/apps/*.h ${PROJECT_SOURCE_DIR}/apps/*.cpp
       ${PROJECT_SOURCE_DIR}/tests/*.h ${PROJECT_SOURCE_DIR}/tests/*.cpp
       ${PROJECT_SOURCE_DIR}/tools/*.cpp)
  add_test(NAME clang_format
           COMMAND ${FASTRT_CLANG_FORMAT} --dry-run --Werror ${FASTRT_FORMATTED_SOURCES})
else()
  # Shown as skipped, not silently absent (scripts/install-deps.sh installs clang-format).
  add_test(NAME clang_format COMMAND ${CMAKE_COMMAND} -E echo
           "clang-format not found: apt-get install clang-format")
  set_tests_properties(clang_format PROPERTIES SKIP_REGULAR_EXPRESSION "clang-format not found")
endif()

# SLURM job scripts (scripts/slurm/) against a real single-node SLURM brought up once by the
# slurm.start fixture and taken down by slurm.stop (which runs even when a test fails). Each
# skips (exit 77) with a message where SLURM or munge is missing or the daemons cannot start.
if(TARGET fastrt-mpi)
  find_package(Python3 COMPONENTS Interpreter QUIET)
  if(Python3_Interpreter_FOUND)
    set(FASTRT_SLURM_TEST ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_jobs.py)
    add_test(NAME slurm.start COMMAND ${Python3_EXECUTABLE} ${FASTRT_SLURM_TEST} --build ${PROJECT_BINARY_DIR} start)
    add_test(NAME slurm.stop COMMAND ${Python3_EXECUTABLE} ${FASTRT_SLURM_TEST} --build ${PROJECT_BINARY_DIR} stop)
    set_tests_properties(slurm.start PROPERTIES FIXTURES_SETUP fastrt_slurm TIMEOUT 120 RUN_SERIAL TRUE
                                                SKIP_RETURN_CODE 77)
    set_tests_properties(slurm.stop PROPERTIES FIXTURES_CLEANUP fastrt_slurm TIMEOUT 120 RUN_SERIAL TRUE
                                               SKIP_RETURN_CODE 77)
    foreach(case bits timelimit requeue requeue_cap scancel unanswered shared array array_resume messages
                 movie movie_requeue)
      add_test(NAME slurm.${case}
               COMMAND ${Python3_EXECUTABLE} ${FASTRT_SLURM_TEST} --build ${PROJECT_BINARY_DIR} ${case})
      set_tests_properties(slurm.${case} PROPERTIES FIXTURES_REQUIRED fastrt_slurm TIMEOUT 300
                                                    RESOURCE_LOCK fastrt_slurm_jobs
                                                    RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
    endforeach()
    # slurm.timelimit spends a minute waiting for SLURM's limit with its worker frozen: it runs
    # first (COST orders a fresh clone's tests), beside the unit tests rather than alone.
    set_tests_properties(slurm.start PROPERTIES COST 100000)
    set_tests_properties(slurm.timelimit PROPERTIES RUN_SERIAL FALSE COST 90000)
    # fastrt-mpi across two "hosts" made of network namespaces, over TCP.
    add_test(NAME multihost.netns
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/multihost/netns_mpi.sh ${PROJECT_BINARY_DIR})
    set_tests_properties(multihost.netns PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
  endif()
endif()

# tools/ray_speed.cpp (scripts/bench/rays.py's structure-alone speeds): its ray counts.
if(TARGET fastrt_ray_speed)
  find_package(Python3 COMPONENTS Interpreter QUIET)
  if(Python3_Interpreter_FOUND)
    add_test(NAME tools.ray_speed
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/ray_speed_check.py
                     ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
    set_tests_properties(tools.ray_speed PROPERTIES TIMEOUT 120)
  endif()
endif()
