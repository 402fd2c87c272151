# gridlight-editor: GLFW window + Vulkan swapchain + Dear ImGui 1.86 panels over the GPU frame graph.
# Debian's libimgui.a (PkgConfig::IMGUI) already contains the GLFW and Vulkan backends.
file(GLOB gl_editor_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gridlight-editor ${gl_editor_sources})
target_link_libraries(gridlight-editor PRIVATE gridlight::render gridlight::runtime gridlight::ecs gridlight::options
                                               PkgConfig::IMGUI glfw Vulkan::Vulkan nlohmann_json::nlohmann_json)
