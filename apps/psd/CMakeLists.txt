add_executable(psd main.cpp common.cpp evaluate.cpp match.cpp bound.cpp)
target_include_directories(psd PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(psd PRIVATE psd_core psd_io psd_warnings)
set_target_properties(psd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
