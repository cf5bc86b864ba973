# The pbrview executable: main.cpp plus one cmd_<name>.cpp per subcommand (compiled directly into
# the executable so that their static registrars run). Written to build/pbrview.
file(GLOB pbr_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(pbrview ${pbr_cli_sources})
target_link_libraries(pbrview PRIVATE pbr_core CLI11::CLI11 Threads::Threads)
set_target_properties(pbrview PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
