cmake_minimum_required(VERSION 3.18)
project(git-meshlog VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# MESHLOG_SANITIZE: every target built with AddressSanitizer and UndefinedBehaviorSanitizer (a UB
# report aborts, as an ASan one does), for scripts/test-sanitizers.sh. MESHLOG_FUZZ (Clang only,
# implies MESHLOG_SANITIZE): all code also gets libFuzzer's coverage instrumentation, and each
# fuzz/*.cpp becomes a libFuzzer target fuzz-<name>.
option(MESHLOG_SANITIZE "Build with ASan and UBSan" OFF)
option(MESHLOG_FUZZ "Build the libFuzzer targets (Clang)" OFF)
# MESHLOG_TSAN: every target built with ThreadSanitizer instead, for scripts/test-tsan.sh (TSan
# cannot be combined with ASan).
option(MESHLOG_TSAN "Build with ThreadSanitizer" OFF)
if(MESHLOG_TSAN)
  if(MESHLOG_SANITIZE OR MESHLOG_FUZZ)
    message(FATAL_ERROR "MESHLOG_TSAN cannot be combined with MESHLOG_SANITIZE or MESHLOG_FUZZ")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=thread)
endif()
if(MESHLOG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MESHLOG_FUZZ needs Clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  set(MESHLOG_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(MESHLOG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBGIT2 REQUIRED IMPORTED_TARGET libgit2)
find_package(assimp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(fmt REQUIRED)
find_package(Catch2 REQUIRED)
find_package(PNG REQUIRED)
# libgit2 and libpng are linked from the static archives of Debian's -dev packages, when the
# program links so: libgit2 without the objects of its TLS streams, SSH transport and Negotiate
# authentication, which git/libgit2_stand_ins stands in for by --wrap (git-meshlog never has
# libgit2 make a connection), and so without mbedTLS's TLS, libssh2, OpenSSL and GSSAPI. Loading
# all as 17 shared libraries, relocating OpenSSL's tables and setting up TLS and SSH cost
# every git-meshlog process about 5 ms, of the 13 ms a warm log of a small history took
# (bench/startup.sh). Otherwise the shared libraries, and the stand-in for mbedTLS's CA bundle
# reader binds by interposition.
set(MESHLOG_ARCHIVES git2 mbedcrypto http_parser pcre2-8 png16 z)
set(MESHLOG_WRAPPED git_mbedtls_stream_global_init git_mbedtls_stream_new git_mbedtls_stream_wrap
    git_mbedtls__set_cert_location git_transport_ssh_global_init git_smart_subtransport_ssh
    git_http_auth_negotiate)
set(MESHLOG_ARCHIVE_PATHS)
foreach(name ${MESHLOG_ARCHIVES})
  find_library(MESHLOG_ARCHIVE_${name} NAMES lib${name}.a)
  list(APPEND MESHLOG_ARCHIVE_PATHS ${MESHLOG_ARCHIVE_${name}})
endforeach()
set(MESHLOG_WRAP_OPTIONS)
foreach(symbol ${MESHLOG_WRAPPED})
  list(APPEND MESHLOG_WRAP_OPTIONS -Wl,--wrap=${symbol})
endforeach()
if(NOT DEFINED MESHLOG_STATIC_LINKS)
  try_compile(MESHLOG_STATIC_LINKS ${CMAKE_CURRENT_BINARY_DIR}/libgit2_static_check
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cmake/libgit2_static_check.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/src/git/libgit2_stand_ins.cpp
    CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${LIBGIT2_INCLUDE_DIRS};${CMAKE_CURRENT_SOURCE_DIR}/src"
    COMPILE_DEFINITIONS -DMESHLOG_LIBGIT2_STATIC=1
    LINK_OPTIONS ${MESHLOG_WRAP_OPTIONS}
    LINK_LIBRARIES ${MESHLOG_ARCHIVE_PATHS} rt
    CXX_STANDARD 20)
endif()
add_library(meshlog_linked INTERFACE)
if(MESHLOG_STATIC_LINKS)
  target_link_libraries(meshlog_linked INTERFACE ${MESHLOG_ARCHIVE_PATHS} rt)
  target_include_directories(meshlog_linked INTERFACE ${LIBGIT2_INCLUDE_DIRS} ${PNG_INCLUDE_DIRS})
  # The stand-ins are only referenced from libgit2.a, which comes after libmeshlog.a.
  target_link_options(meshlog_linked INTERFACE ${MESHLOG_WRAP_OPTIONS}
                      -Wl,--undefined=__wrap_git_mbedtls_stream_global_init)
  target_compile_definitions(meshlog_linked INTERFACE MESHLOG_LIBGIT2_STATIC=1)
else()
  message(STATUS "libgit2 does not link from its archives with the stand-ins: linking it shared")
  target_link_libraries(meshlog_linked INTERFACE PkgConfig::LIBGIT2 PNG::PNG)
  target_link_options(meshlog_linked INTERFACE -Wl,--undefined=mbedtls_x509_crt_parse_file)
endif()

# Everything under src/ but the entry point is one library, so tests and benchmarks link the
# same code the tool runs.
file(GLOB_RECURSE MESHLOG_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(REMOVE_ITEM MESHLOG_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/main.cpp)
# The keyframe cache's engine version: a hash of the sources that make what it keeps. src/history
# is among them because of keyframes: load_frames decides how the keyframe stored under a blob's
# key is made (load_mesh, then make_keyframe) and when one is stored, and resolve_lfs which bytes
# an LFS pointer's key stands for. (compare_parts results need it less: their key hashes every
# input of that pure function.) All of history/ is hashed, so a file added there is not missed.
file(GLOB_RECURSE MESHLOG_ENGINE_FILES CONFIGURE_DEPENDS src/io/* src/analysis/* src/util/*
     src/history/*)
set(MESHLOG_ENGINE_ID ${CMAKE_CURRENT_BINARY_DIR}/generated/engine_id.cpp)
add_custom_command(OUTPUT ${MESHLOG_ENGINE_ID}
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${MESHLOG_ENGINE_ID}
          "-DEXTRA=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/engine_id.cmake
  DEPENDS ${MESHLOG_ENGINE_FILES} cmake/engine_id.cmake
  COMMENT "Hashing the keyframe sources")
# The HTML page's scripts and style sheet are ordinary files, copied into the binary as byte
# arrays when they change.
set(MESHLOG_HTML_FILES page.html page.css viewer.js timeline.js page.js)
list(TRANSFORM MESHLOG_HTML_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/src/render/html/
     OUTPUT_VARIABLE MESHLOG_HTML_PATHS)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/html_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/src/render/html
          "-DFILES=${MESHLOG_HTML_FILES}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/html_assets.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${MESHLOG_HTML_PATHS} cmake/embed_files.cmake VERBATIM)
add_library(meshlog STATIC ${MESHLOG_SOURCES} ${MESHLOG_ENGINE_ID}
            ${CMAKE_CURRENT_BINARY_DIR}/html_assets.cpp)
target_include_directories(meshlog PUBLIC src)
target_compile_options(meshlog PRIVATE -Wall -Wextra)
target_compile_definitions(meshlog PUBLIC MESHLOG_VERSION="${PROJECT_VERSION}")
target_link_libraries(meshlog PUBLIC meshlog_linked Eigen3::Eigen OpenMeshCore fmt::fmt
                      ${CMAKE_DL_LIBS})
# Assimp is not linked: io/assimp_library loads it (dlopen) in the processes that read a format
# the native readers do not take, by the SONAME of the library found here.
target_include_directories(meshlog PUBLIC
  $<TARGET_PROPERTY:assimp::assimp,INTERFACE_INCLUDE_DIRECTORIES>)
set_property(SOURCE src/io/assimp_library.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  MESHLOG_ASSIMP_LIBRARY="$<TARGET_SONAME_FILE_NAME:assimp::assimp>")

add_executable(git-meshlog src/cli/main.cpp)
target_link_libraries(git-meshlog PRIVATE meshlog)
target_compile_options(git-meshlog PRIVATE -Wall -Wextra)

# The fixture generator: keyframe sequences with known, injected edits and their truth.
file(GLOB MESHLOG_FIXTURE_SOURCES CONFIGURE_DEPENDS fixtures/*.cpp)
list(REMOVE_ITEM MESHLOG_FIXTURE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/main.cpp)
add_library(meshlog_fixtures STATIC ${MESHLOG_FIXTURE_SOURCES})
target_include_directories(meshlog_fixtures PUBLIC fixtures)
target_link_libraries(meshlog_fixtures PUBLIC meshlog)
add_executable(meshlog-fixtures fixtures/main.cpp)
target_link_libraries(meshlog-fixtures PRIVATE meshlog_fixtures)

# Benchmarks: each bench/*.cpp is one program that prints its numbers.
file(GLOB MESHLOG_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
foreach(src ${MESHLOG_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench-${name} ${src})
  target_link_libraries(bench-${name} PRIVATE meshlog_fixtures)
  target_compile_definitions(bench-${name} PRIVATE
    MESHLOG_SHARED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared")
endforeach()

# The seed corpus of the fuzz targets (tests/fuzz/) is written by this program, from the test
# suite's model builders and the Assimp seeds.
add_executable(meshlog-fuzz-seeds fuzz/seeds/write_seeds.cpp)
target_include_directories(meshlog-fuzz-seeds PRIVATE tests)
target_link_libraries(meshlog-fuzz-seeds PRIVATE meshlog_fixtures)

# Fuzz targets: each fuzz/*.cpp is one libFuzzer target; its seeds are tests/fuzz/<name>/.
if(MESHLOG_FUZZ)
  file(GLOB MESHLOG_FUZZ_SOURCES CONFIGURE_DEPENDS fuzz/*.cpp)
  foreach(src ${MESHLOG_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(fuzz-${name} ${src})
    target_link_libraries(fuzz-${name} PRIVATE meshlog_fixtures)
    target_link_options(fuzz-${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

enable_testing()
file(GLOB_RECURSE MESHLOG_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
add_executable(meshlog_tests ${MESHLOG_TEST_SOURCES})
target_include_directories(meshlog_tests PRIVATE tests)
target_link_libraries(meshlog_tests PRIVATE meshlog_fixtures Catch2::Catch2)
target_compile_definitions(meshlog_tests PRIVATE
  MESHLOG_BINARY="$<TARGET_FILE:git-meshlog>"
  MESHLOG_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  MESHLOG_SHARED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared")
add_dependencies(meshlog_tests git-meshlog)
include(Catch)
catch_discover_tests(meshlog_tests)

# The HTML page in headless chromium (tests/browser/): puppeteer-core is installed from npm into
# build/browser on the first run, at the version tests/browser/package-lock.json pins.
add_test(NAME browser.page
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/browser/run.sh $<TARGET_FILE:git-meshlog>
          ${CMAKE_CURRENT_BINARY_DIR}/browser page.test.cjs)
set_tests_properties(browser.page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)

install(TARGETS git-meshlog RUNTIME DESTINATION bin)

# The man page: man/git-meshlog.1.scd -> git-meshlog.1 with scdoc (Debian's scdoc package).
find_program(SCDOC scdoc)
if(SCDOC)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/git-meshlog.1
    COMMAND ${SCDOC} < ${CMAKE_CURRENT_SOURCE_DIR}/man/git-meshlog.1.scd
            > ${CMAKE_CURRENT_BINARY_DIR}/git-meshlog.1
    DEPENDS man/git-meshlog.1.scd VERBATIM)
  add_custom_target(man ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/git-meshlog.1)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/git-meshlog.1 DESTINATION share/man/man1)
endif()
