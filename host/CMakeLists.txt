# host/: the trainer and the `imucal` command. Exceptions are fine here; they stop at main().
#
# One static library per folder of host/src (a module), linked along the include graph, which is
# acyclic (a module includes only the modules it links):
#
#   io          readers, the Recording, atomic files, errors, units, names, JSON  common, Eigen, JSON,
#                                                                                 fast_float
#   model       the calibration and model JSON files, blob files                  io, runtime
#   sim         the simulated IMU (Table 5.1), scenarios                          io, model
#   calib       six-position, rate test, least squares, multi-position, Ferraris  io, model, noise, Ceres
#   noise       Allan deviations and the noise fit                                io
#   protocol    test protocols (JSON), matched to a recording, truth columns      io, model, calib
#   train       the network trainer                                               io, model, sim, calib
#   apply       the target runtime over a recording (`imucal apply`)              io, model, runtime
#   reference   the double-precision forward pass the float runtime is held to    io, common
#   eval        corrections side by side against truth, the oracle; truth-less    io, model, sim, apply,
#               checks (|a| = g, Earth rate, commanded rates, known angles)       calib, protocol
#   demo        the whole chain on the simulated default                          calib, sim, apply
#   align       a reference on its own clock: offset, skew, truth columns         io, model
#   experiment  the thesis's experiments by name: configs, steps, tables     io
#   report      the HTML report of a run directory (`imucal report`), gnuplot     io
#   cli         the `imucal` command: flags, one call into a module, printing     all of the above, CLI11
#
# Each test links the modules it tests (tests/CMakeLists.txt); CLI11 reaches only the command.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(FastFloat 3.9 REQUIRED)  # libfast-float-dev: the csv reader's number parser
find_package(Threads REQUIRED)  # io/worker_threads: the OADEV sweep and the csv reader on several cores

# imucal_host_module(NAME [DEPS target ...]): imucal_<NAME> (alias imucal::<NAME>) from
# src/<NAME>/**/*.cpp; the include root is src/, so a module's headers are "<NAME>/file.hpp".
function(imucal_host_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(imucal_${name} STATIC ${srcs})
  add_library(imucal::${name} ALIAS imucal_${name})
  target_include_directories(imucal_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(imucal_${name} PRIVATE -Wall -Wextra)
  target_link_libraries(imucal_${name} PUBLIC ${M_DEPS})
endfunction()

imucal_host_module(io DEPS imucal::common Eigen3::Eigen nlohmann_json::nlohmann_json FastFloat::fast_float
                      Threads::Threads)
imucal_host_module(model DEPS imucal::io imucal::runtime)
imucal_host_module(sim DEPS imucal::io imucal::model)
imucal_host_module(calib DEPS imucal::io imucal::model imucal::noise Ceres::ceres)
imucal_host_module(noise DEPS imucal::io)
imucal_host_module(protocol DEPS imucal::io imucal::model imucal::calib)
imucal_host_module(train DEPS imucal::io imucal::model imucal::sim imucal::calib)
imucal_host_module(apply DEPS imucal::io imucal::model imucal::runtime)
imucal_host_module(reference DEPS imucal::io imucal::common)
imucal_host_module(eval DEPS imucal::io imucal::model imucal::sim imucal::apply imucal::calib imucal::protocol)
imucal_host_module(demo DEPS imucal::calib imucal::sim imucal::apply)
imucal_host_module(align DEPS imucal::io imucal::model)
imucal_host_module(experiment DEPS imucal::io)
imucal_host_module(report DEPS imucal::io)

# The command: cli/ is not a library; its sources are the executable.
file(GLOB IMUCAL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(imucal ${IMUCAL_CLI_SOURCES})
target_compile_options(imucal PRIVATE -Wall -Wextra)
target_link_libraries(imucal PRIVATE imucal::calib imucal::noise imucal::train imucal::eval imucal::demo
                      imucal::apply imucal::align imucal::experiment imucal::report CLI11::CLI11)
# `imucal experiment` finds experiments/thesis/*.json here unless installed or told otherwise.
target_compile_definitions(imucal PRIVATE IMUCAL_EXPERIMENTS_DIR="${PROJECT_SOURCE_DIR}/experiments/thesis")
