# Included by ctest before it runs the tests (tests/CMakeLists.txt): the environment it gives
# every test process.
set(ENV{PBRVIEW_NO_CACHE} 1)
