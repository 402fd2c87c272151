#include "editor/app.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "ecs/components/area_light.h"
#include "ecs/components/directional_light.h"
#include "ecs/components/point_light.h"
#include "ecs/components/spot_light.h"
#include "editor/editor_state.h"
#include "editor/frame_log.h"
#include "editor/panels.h"
#include "editor/presenter.h"
#include "editor/script.h"
#include "editor/widgets.h"
#include "render/gpu_renderer.h"
#include "render/vk/context.h"
#include "runtime/image.h"
#include "runtime/log.h"
#include "runtime/process.h"
#include "runtime/scene/scene_file.h"

namespace editor {

namespace {

const char* k_usage =
    "usage: gridlight-editor [SCENE] [--script FILE] [--frame-log FILE] [--set key=value]... [--progressive N]\n"
    "                        [--viewport WxH] [--validation] [--sync-validation]\n"
    "  SCENE              a built-in scene name, a .json scene file or a .gltf/.glb file (default cornell)\n"
    "  --script FILE      replay UI actions through injected input, then exit (see editor/script.h)\n"
    "  --frame-log FILE   write one JSON line per rendered frame (passes, culled, imported, counters)\n"
    "  --set key=value    a render setting (gridlight render --help-settings), saved with the scene\n"
    "  --progressive N    frames of refinement after each change (default 8)\n"
    "  --viewport WxH     size of the rendered frame in the window (default 544x408; 64x64 to 752x548)\n"
    "  --validation       Vulkan validation layer on; any message makes the exit code 1\n"
    "  --sync-validation  also synchronization validation\n";

void glfw_error(int code, const char* text) { rt::log_error("glfw error ", code, ": ", text ? text : "?"); }

// GLFW and the window, released in reverse order whatever happens.
struct Glfw {
    GLFWwindow* window = nullptr;
    bool initialised = false;
    ~Glfw() {
        if (window) glfwDestroyWindow(window);
        if (initialised) glfwTerminate();
    }
};

struct ImGuiSession {
    bool context = false, platform = false;
    ~ImGuiSession() {
        if (platform) ImGui_ImplGlfw_Shutdown();
        if (context) ImGui::DestroyContext();
    }
};

int fail(const std::string& message) {
    std::fprintf(stderr, "gridlight-editor: %s\n", message.c_str());
    return 1;
}

}  // namespace

bool parse_options(int argc, char** argv, AppOptions& o, int& code) {
    code = 0;
    bool scene_given = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&](const char* what) -> const char* {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "gridlight-editor: %s needs a value\n%s", what, k_usage);
                code = 2;
                return nullptr;
            }
            return argv[++i];
        };
        if (a == "--help" || a == "-h") {
            std::fputs(k_usage, stdout);
            return false;
        } else if (a == "--script") {
            const char* v = value("--script");
            if (!v) return false;
            o.script = v;
        } else if (a == "--frame-log") {
            const char* v = value("--frame-log");
            if (!v) return false;
            o.frame_log = v;
        } else if (a == "--set") {
            const char* v = value("--set");
            if (!v) return false;
            o.settings.push_back(v);
        } else if (a == "--progressive") {
            const char* v = value("--progressive");
            if (!v) return false;
            char* end = nullptr;
            const long n = std::strtol(v, &end, 10);
            if (!end || *end || n < 0 || n > 10000) {
                std::fprintf(stderr, "gridlight-editor: --progressive: '%s' is not a count in 0..10000\n", v);
                code = 2;
                return false;
            }
            o.progressive = int(n);
        } else if (a == "--viewport") {
            const char* v = value("--viewport");
            if (!v) return false;
            int w = 0, h = 0;
            char tail = 0;
            if (std::sscanf(v, "%dx%d%c", &w, &h, &tail) != 2 || w < 64 || h < 64 || w > o.width - 400 ||
                h > o.height - 100) {
                std::fprintf(stderr, "gridlight-editor: --viewport '%s': expected WxH with 64 <= W <= %d, 64 <= H <= %d\n", v,
                             o.width - 400, o.height - 100);
                code = 2;
                return false;
            }
            o.view_w = w;
            o.view_h = h;
        } else if (a == "--validation") {
            o.validation = true;
        } else if (a == "--sync-validation") {
            o.validation = o.sync_validation = true;
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "gridlight-editor: unknown option '%s'\n%s", a.c_str(), k_usage);
            code = 2;
            return false;
        } else if (scene_given) {
            std::fprintf(stderr, "gridlight-editor: unexpected argument '%s'\n%s", a.c_str(), k_usage);
            code = 2;
            return false;
        } else {
            o.scene = a;
            scene_given = true;
        }
    }
    return true;
}

int run_app(const AppOptions& opt) {
    rt::tune_process_for_vulkan();
    std::unique_ptr<ScriptPlayer> player;
    if (!opt.script.empty()) {
        auto cmds = load_script(opt.script);
        if (!cmds) return fail(cmds.error().message);
        player = std::make_unique<ScriptPlayer>(std::move(*cmds));
    }
    FrameLog log;
    if (!opt.frame_log.empty()) {
        rt::Status s = log.open(opt.frame_log);
        if (!s) return fail(s.error().message);
    }

    EditorState st;
    st.scene_arg = opt.scene;
    st.progressive_frames = opt.progressive;
    st.view_w = opt.view_w;
    st.view_h = opt.view_h;
    {
        auto scene = rt::load_scene(opt.scene);
        if (!scene) return fail(scene.error().message);
        st.scene = std::move(*scene);
    }
    for (const std::string& kv : opt.settings) {
        rt::Status s = st.scene.settings.set_assignment(kv, "--set");
        if (!s) return fail(s.error().message);
    }
    st.selected = first_light(st.scene);
    st.history.reset(st.scene);
    st.save_path = opt.scene.size() > 5 && opt.scene.substr(opt.scene.size() - 5) == ".json" ? opt.scene
                                                                                            : "out/" + opt.scene + ".json";

    Glfw glfw;
    glfwSetErrorCallback(glfw_error);
    if (!glfwInit()) return fail("glfwInit failed (is DISPLAY set? tests run under xvfb-run)");
    glfw.initialised = true;
    if (!glfwVulkanSupported()) return fail("GLFW finds no Vulkan loader");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    glfw.window = glfwCreateWindow(opt.width, opt.height, "gridlight editor", nullptr, nullptr);
    if (!glfw.window) return fail("cannot create the window");

    render::vk::ContextOptions co;
    co.app_name = "gridlight-editor";
    co.validation = opt.validation;
    co.sync_validation = opt.sync_validation;
    uint32_t n_ext = 0;
    const char** ext = glfwGetRequiredInstanceExtensions(&n_ext);
    for (uint32_t i = 0; i < n_ext; ++i) co.instance_extensions.push_back(ext[i]);
    co.device_extensions.push_back("VK_KHR_swapchain");
    auto ctx = render::vk::Context::create(co);
    if (!ctx) return fail(ctx.error().message);
    st.ctx = ctx->get();
    {
        auto r = render::GpuRenderer::create(**ctx);
        if (!r) return fail(r.error().message);
        st.renderer = std::move(*r);
    }

    int code = 0;
    {
        ImGuiSession imgui;
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        imgui.context = true;
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;   // the layout is fixed; nothing is written beside the scene
        ImGui::StyleColorsDark();
        ImGui::GetStyle().WindowRounding = 0.0f;
        if (!ImGui_ImplGlfw_InitForVulkan(glfw.window, true)) return fail("ImGui_ImplGlfw_InitForVulkan failed");
        imgui.platform = true;
        auto presenter = Presenter::create(**ctx, glfw.window);
        if (!presenter) return fail(presenter.error().message);
        const VkExtent2D ext2 = (*presenter)->extent();

        while (!glfwWindowShouldClose(glfw.window)) {
            if (player || !st.idle()) glfwPollEvents();
            else glfwWaitEventsTimeout(0.05);

            auto rendered = render_if_needed(st);
            if (!rendered) {
                code = fail(rendered.error().message);
                break;
            }
            if (*rendered && log.is_open())
                log.write(st.frame_index - 1, player ? player->current_line() : 0, st.last, st.scene.settings);

            ImGui_ImplVulkan_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            if (player) {
                rt::Status s = player->step(st, io);
                if (!s) {
                    code = fail(s.error().message);
                    break;
                }
            }
            ImGui::NewFrame();
            widgets().begin_frame();
            draw_panels(st, float(ext2.width), float(ext2.height));
            widgets().end_frame();
            ImGui::Render();

            ViewportPixels vp;
            vp.x = st.view_x;
            vp.y = st.view_y;
            vp.width = st.view_w;
            vp.height = st.view_h;
            vp.bgra = st.viewport_bgra.empty() ? nullptr : st.viewport_bgra.data();
            const std::string shot = player ? player->take_screenshot_request() : std::string();
            rt::Image image;
            rt::Status s = (*presenter)->draw(&vp, ImGui::GetDrawData(), shot.empty() ? nullptr : &image);
            if (!s) {
                code = fail(s.error().message);
                break;
            }
            if (!shot.empty()) {
                rt::Status w = rt::write_png_display(image, shot);
                if (!w) {
                    code = fail(w.error().message);
                    break;
                }
                rt::log_info("editor: wrote ", shot);
            }
            if (player && player->finished()) break;
        }
    }
    st.renderer.reset();
    if (opt.validation) {
        const int msgs = (*ctx)->validation_errors() + (*ctx)->validation_warnings();
        if (msgs > 0) {
            std::fprintf(stderr, "gridlight-editor: %d validation message(s)\n", msgs);
            if (code == 0) code = 1;
        }
    }
    return code;
}

}  // namespace editor
