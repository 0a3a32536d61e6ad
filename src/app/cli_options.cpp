#include "app/cli_options.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <vector>

#include "app/exit_codes.h"
#include "common/base/message_text.h"
#include "common/scene/scene_limits.h"

namespace fastrt {

namespace {

template <typename T>
void remember(CliOptions& o, T RenderSettings::*member, const char* key, T value) {
    o.setting_values.*member = value;
    o.settings_given.emplace_back(key);
}

// A bool setting is "on" or "off" on the command line.
void add_setting_option(CLI::App& app, CliOptions& o, const SettingField<bool>& f) {
    app.add_option_function<std::string>(
           f.flag, [&o, f](const std::string& v) { remember(o, f.member, f.key, v == "on"); },
           f.help)
        ->check(CLI::IsMember({"on", "off"}));
}

template <typename T>
void add_setting_option(CLI::App& app, CliOptions& o, const SettingField<T>& f) {
    CLI::Option* option = app.add_option_function<T>(
        f.flag, [&o, f](const T& v) { remember(o, f.member, f.key, v); }, f.help);
    if (f.choice_count > 0) {
        option->check(
            CLI::IsMember(std::vector<T>(f.choices.begin(), f.choices.begin() + f.choice_count)));
    } else if (f.min > 0 || f.max < Bounds::kInf) {
        option->check(CLI::Range(static_cast<T>(f.min), static_cast<T>(f.max)));
    } else if (!std::is_unsigned_v<T>) {
        option->check(CLI::NonNegativeNumber);
    }
}

// CLI11's messages quote option values as given. Each argument that is not already short and
// printable is shown as printable() writes it (escaped, cut), so that a value can neither break
// the message into lines, nor drive the terminal, nor make it echo a megabyte; whatever else the
// message holds is made one line.
std::string with_arguments_quoted(const std::string& message, int argc, char** argv) {
    std::vector<std::string_view> hostile;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg(argv[i]);
        if (!arg.empty() && printable(arg) != arg) hostile.push_back(arg);
    }
    // Longest first: an argument that contains another is replaced whole.
    std::sort(hostile.begin(), hostile.end(),
              [](std::string_view a, std::string_view b) { return a.size() > b.size(); });
    std::string out;
    std::string plain;
    for (std::size_t i = 0; i < message.size();) {
        const auto it = std::find_if(hostile.begin(), hostile.end(), [&](std::string_view arg) {
            return message.compare(i, arg.size(), arg) == 0;
        });
        if (it == hostile.end()) {
            plain += message[i++];
            continue;
        }
        out += one_line(plain) + printable(*it);
        plain.clear();
        i += it->size();
    }
    return out + one_line(plain);
}

}  // namespace

// The size limits are the scene loaders' (scene_limits.h): an override cannot ask for more than
// a scene could.
void add_cli_options(CLI::App& app, CliOptions& o) {
    app.add_option("scene", o.scene_path,
                   "Scene file (.json, or Tachyon .dat); omitted: the bundled default scene");
    app.add_flag("--lenient", o.lenient,
                 "Tachyon scenes: skip unsupported keywords with a warning instead of failing");
    app.add_option("-o,--output", o.output, "Output PNG (8-bit sRGB); default <scene>.png");
    app.add_option("--exr", o.exr_path, "Also write the linear float image as OpenEXR");
    app.add_option("--stats", o.stats_path, "Write a JSON report: times, rays by kind, threads");
    app.add_option("--heatmap", o.heatmap_path, "Write the image with refined pixels in red");
    app.add_option("--reference", o.reference_path,
                   "Report RMSE, relative MSE and PSNR against this image (.exr: linear; "
                   ".png: 8-bit sRGB)");
    app.add_option("--width", o.width, "Override the scene's image width")
        ->check(CLI::Range(std::int64_t{1}, kMaxImageSide));
    app.add_option("--height", o.height, "Override the scene's image height")
        ->check(CLI::Range(std::int64_t{1}, kMaxImageSide));
    app.add_option("--threads", o.threads, "Render threads (1 = serial); default: all usable cores")
        ->check(CLI::Range(1, 4096));
    app.add_option("--tile-rows", o.tile_rows,
                   "Rows per tile (default: chosen from the image and the workers)")
        ->check(CLI::Range(std::int64_t{1}, kMaxImageSide));
    app.add_option("--tile-cols", o.tile_cols, "Columns per tile (default: full-width bands)")
        ->check(CLI::Range(std::int64_t{1}, kMaxImageSide));
    app.add_option("--sampling", o.sampling,
                   "naive (both adaptive parts off) or adaptive (both on)")
        ->check(CLI::IsMember({"naive", "adaptive"}));
    app.add_flag("--hard-shadows", o.hard_shadows,
                 "Area lights act as points at their centres: one shadow ray, no penumbra");
    for_each_setting([&](const auto& f) {
        if (f.flag != nullptr) add_setting_option(app, o, f);
    });
    app.add_option("--checkpoint", o.checkpoint_path,
                   "Append every finished tile to this file, so an interrupted render can resume");
    app.add_flag(
        "--resume", o.resume,
        "Render only the tiles the --checkpoint file lacks (a missing file starts afresh)");
    app.add_option("--preview-every", o.preview_every_seconds,
                   "Rewrite <output>.preview.png with the tiles done so far every SECONDS")
        ->check(CLI::NonNegativeNumber);
    app.add_flag("-v,--verbose", o.verbose, "Print the scene plan and settings");
    app.add_flag("-q,--quiet", o.quiet, "Print nothing but errors");
}

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const char* program,
                                      bool speaking) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return speaking ? app.exit(e) : kExitOk;
    } catch (const CLI::ParseError& e) {
        if (speaking) {
            std::fprintf(stderr, "%s: %s\n", program,
                         with_arguments_quoted(e.what(), argc, argv).c_str());
        }
        return kExitBadInput;
    }
    return std::nullopt;
}

RenderSettings effective_settings(const RenderSettings& scene_settings, const CliOptions& o) {
    RenderSettings s = scene_settings;
    if (!o.sampling.empty()) s.adaptive_aa = s.adaptive_shadows = (o.sampling == "adaptive");
    if (o.hard_shadows) s.hard_shadows = true;
    for_each_setting([&](const auto& f) {
        const auto& given = o.settings_given;
        if (std::find(given.begin(), given.end(), f.key) != given.end()) {
            s.*f.member = o.setting_values.*f.member;
        }
    });
    return s;
}

void apply_image_size(Scene& scene, const CliOptions& o) {
    const double old_aspect = static_cast<double>(scene.width) / scene.height;
    if (o.width > 0) scene.width = o.width;
    if (o.height > 0) scene.height = o.height;
    // Pixels stay square: a frustum window widens or narrows to the new aspect about its
    // centre, as Tachyon recomputes its window from the resolution (-res). Without a frustum
    // the camera follows the image aspect already.
    Camera& cam = scene.camera;
    const double new_aspect = static_cast<double>(scene.width) / scene.height;
    if (cam.use_frustum && new_aspect != old_aspect) {
        const double centre = 0.5 * (double(cam.frustum_left) + cam.frustum_right);
        const double half =
            0.5 * (double(cam.frustum_right) - cam.frustum_left) * (new_aspect / old_aspect);
        cam.frustum_left = static_cast<float>(centre - half);
        cam.frustum_right = static_cast<float>(centre + half);
    }
    const std::int64_t pixels = std::int64_t{scene.width} * scene.height;
    if (pixels > kMaxImagePixels) {
        throw std::invalid_argument("image of " + std::to_string(scene.width) + "x" +
                                    std::to_string(scene.height) + " pixels is too large (limit " +
                                    std::to_string(kMaxImagePixels) + " pixels)");
    }
}

std::string output_png_path(const CliOptions& o) {
    if (!o.output.empty()) return o.output;
    if (o.scene_path.empty()) return "default.png";
    return std::filesystem::path(o.scene_path).stem().string() + ".png";
}

std::string preview_png_path(const CliOptions& o) {
    std::string out = output_png_path(o);
    const std::string ext = ".png";
    if (out.size() > ext.size() && out.compare(out.size() - ext.size(), ext.size(), ext) == 0) {
        out.resize(out.size() - ext.size());
    }
    return out + ".preview.png";
}

}  // namespace fastrt
