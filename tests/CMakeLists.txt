find_package(GTest REQUIRED)
file(GLOB pbr_test_areas LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(area_dir IN LISTS pbr_test_areas)
    if(IS_DIRECTORY "${area_dir}" AND EXISTS "${area_dir}/CMakeLists.txt")
        add_subdirectory("${area_dir}")
    endif()
endforeach()

# Every test runs with the on-disk IBL cache off, so that no result depends on what an earlier
# run left in ~/.cache and nothing is written into $HOME; the cache's own tests (ibl_cache_test,
# cli_ibl_cache_*) turn it on explicitly, in their own temporary folders.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/no_ibl_cache.cmake")
