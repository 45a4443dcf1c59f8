marea_add_unit_test(test_functionObjects test_functionObjects.cpp test_functionObjectValues.cpp test_waterLevel.cpp
  test_wallLoads.cpp test_steadyState.cpp test_wallPenetration.cpp)
# docs/functionObjects.md, which the registry is checked against.
target_compile_definitions(test_functionObjects PRIVATE MAREA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
