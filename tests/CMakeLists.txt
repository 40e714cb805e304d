find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per layer (unit; physics against closed forms; scenario; command line).
foreach(layer unit physics scenario cli)
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(layer_sources)
    add_executable(test_${layer} ${layer_sources})
    target_link_libraries(test_${layer} PRIVATE sandwall_core GTest::gtest_main)
    target_include_directories(test_${layer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(test_${layer} PRIVATE SANDWALL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                     SANDWALL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                     SANDWALL_BINARY="$<TARGET_FILE:sandwall>")
    # Only the command-line tests run the executable (the sanitizer build skips it).
    if(layer STREQUAL "cli")
      add_dependencies(test_${layer} sandwall)
    endif()
    gtest_discover_tests(test_${layer} PROPERTIES LABELS ${layer} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()
