# The service's YAML fuzz targets' properties (fuzz/service_yaml_properties.cpp) on
# their seed corpora and saved crash inputs, in CTest and without clang.
optio_test(fuzz DEPS optio_service nlohmann_json::nlohmann_json)
target_sources(test_fuzz PRIVATE "${PROJECT_SOURCE_DIR}/fuzz/service_yaml_properties.cpp")
target_include_directories(test_fuzz PRIVATE "${PROJECT_SOURCE_DIR}/fuzz")
