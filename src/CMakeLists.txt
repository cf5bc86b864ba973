# Every module folder under src/ has its own CMakeLists.txt; target links resolve at generate time,
# so the order below does not matter.
file(GLOB pbr_modules LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(module_dir IN LISTS pbr_modules)
    if(IS_DIRECTORY "${module_dir}" AND EXISTS "${module_dir}/CMakeLists.txt")
        add_subdirectory("${module_dir}")
    endif()
endforeach()

# The executable links whichever modules exist (they are added above, in any order).
foreach(lib IN ITEMS pbr_image pbr_gl pbr_ibl pbr_raster pbr_trace pbr_app pbr_diff)
    if(TARGET ${lib})
        target_link_libraries(pbrview PRIVATE ${lib})
    endif()
endforeach()
