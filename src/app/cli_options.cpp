#include "app/cli_options.h"

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <vector>

#include "app/exit_codes.h"
#include "app/option_suggestion.h"
#include "app/option_values.h"
#include "common/base/message_text.h"
#include "common/scene/quality_presets.h"
#include "common/scene/scene_limits.h"

namespace fastrt {

namespace {

// `read` turns the option's text into its value; its std::invalid_argument becomes CLI11's
// error, printed as "fastrt: <name>: <reason>" (parse_command_line).
template <typename Read>
CLI::Option* add_checked_option(CLI::App& app, const std::string& flags, const std::string& name,
                                const std::string& help, const std::string& type_name, Read read) {
    return app
        .add_option_function<std::string>(
            flags,
            [name, read](const std::string& text) {
                try {
                    read(text);
                } catch (const std::invalid_argument& e) {
                    throw CLI::ValidationError(name, e.what());
                }
            },
            help)
        ->type_name(type_name);
}

void add_integer_option(CLI::App& app, const std::string& flag, int& target, const Bounds& bounds,
                        const std::string& help) {
    add_checked_option(app, flag, flag, help, "INT " + bounds.describe(),
                       [&target, bounds](const std::string& text) {
                           target = static_cast<int>(read_integer_option(text, bounds, INT_MAX));
                       });
}

// An empty name is refused here: "" would otherwise mean the default (or the bundled scene).
void add_file_option(CLI::App& app, const std::string& flags, const std::string& name,
                     std::string& target, const std::string& help) {
    add_checked_option(app, flags, name, help, "FILE", [&target](const std::string& text) {
        check_file_name_option(text);
        target = text;
    });
}

// One of a fixed set of words ("on"/"off", "naive"/"adaptive"); returns its index.
std::size_t read_word(const std::string& text, const std::vector<std::string>& words) {
    for (std::size_t i = 0; i < words.size(); ++i) {
        if (text == words[i]) return i;
    }
    std::string list;
    for (std::size_t i = 0; i < words.size(); ++i) {
        list += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
    }
    throw std::invalid_argument("expected " + list + ", got " + quote_text(text));
}

// "in [1, 1024]", ">= 0" or "4, 5 or 9", for --help.
template <typename T>
std::string range_label(const SettingField<T>& f) {
    return f.choice_count > 0 ? f.range_text() : f.bounds().describe();
}

// The setting's value in a scene that sets none, for --help: "9", "0.01", "on".
template <typename T>
std::string default_text(const SettingField<T>& f) {
    const T value = RenderSettings{}.*f.member;
    if constexpr (std::is_same_v<T, bool>) {
        return value ? "on" : "off";
    } else if constexpr (std::is_same_v<T, float>) {
        return format_float(value);
    } else {
        return std::to_string(value);
    }
}

template <typename T>
std::string help_with_default(const SettingField<T>& f) {
    return std::string(f.help) + " (default " + default_text(f) + ")";
}

void remember(CliOptions& o, const char* key) {
    o.settings_given.emplace_back(key);
}

// A bool setting is "on" or "off" on the command line.
void add_setting_option(CLI::App& app, CliOptions& o, const SettingField<bool>& f) {
    add_checked_option(app, f.flag, f.flag, help_with_default(f), "on|off",
                       [&o, f](const std::string& text) {
                           o.setting_values.*f.member = read_word(text, {"on", "off"}) == 0;
                           remember(o, f.key);
                       });
}

// The numeric settings take the ranges the JSON loader checks (render_settings.h's field list).
void add_setting_option(CLI::App& app, CliOptions& o, const SettingField<int>& f) {
    add_checked_option(app, f.flag, f.flag, help_with_default(f), "INT " + range_label(f),
                       [&o, f](const std::string& text) {
                           const auto v =
                               static_cast<int>(read_integer_option(text, f.bounds(), INT_MAX));
                           if (!f.accepts(v)) {
                               throw std::invalid_argument("must be " + f.range_text() + ", got " +
                                                           std::to_string(v));
                           }
                           o.setting_values.*f.member = v;
                           remember(o, f.key);
                       });
}

void add_setting_option(CLI::App& app, CliOptions& o, const SettingField<float>& f) {
    add_checked_option(app, f.flag, f.flag, help_with_default(f), "NUMBER " + range_label(f),
                       [&o, f](const std::string& text) {
                           o.setting_values.*f.member =
                               static_cast<float>(read_real_option(text, f.bounds(), FLT_MAX));
                           remember(o, f.key);
                       });
}

void add_setting_option(CLI::App& app, CliOptions& o, const SettingField<std::uint64_t>& f) {
    add_checked_option(app, f.flag, f.flag, help_with_default(f), "INT " + range_label(f),
                       [&o, f](const std::string& text) {
                           o.setting_values.*f.member =
                               read_integer_option(text, f.bounds(), UINT64_MAX);
                           remember(o, f.key);
                       });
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

// The progress lines' interval from the environment, where it is set.
void read_progress_interval(CliOptions& o) {
    const char* text = std::getenv(kProgressSecondsVariable);
    if (text == nullptr) return;
    try {
        o.progress_log_seconds = read_real_option(text, Bounds::at_least(0), DBL_MAX);
    } catch (const std::invalid_argument& e) {
        throw CLI::ValidationError(kProgressSecondsVariable, e.what());
    }
}

}  // namespace

// The size limits are the scene loaders' (scene_limits.h): an override cannot ask for more than
// a scene could. Every value goes through option_values.h: decimal only, finite, in range.
void add_cli_options(CLI::App& app, CliOptions& o) {
    app.add_option_function<std::vector<std::string>>(
           "scene",
           [&o](const std::vector<std::string>& texts) {
               for (const std::string& text : texts) {
                   try {
                       check_file_name_option(text);
                   } catch (const std::invalid_argument& e) {
                       throw CLI::ValidationError("scene", e.what());
                   }
               }
               o.scene_paths = texts;
               if (texts.size() == 1) o.scene_path = texts.front();
           },
           "Scene file (.json, .dat or .ac); several: a movie, one frame each; omitted: the "
           "bundled default scene")
        ->type_name("FILE");
    add_file_option(
        app, "--frames", "--frames", o.frames_list,
        "A movie's scenes from a text file, one path per line (relative to its folder)");
    add_checked_option(app, "--frame-range", "--frame-range",
                       "Render only these frames of the movie: 1-100, 1-100x5, 3,5-10", "SPEC",
                       [&o](const std::string& text) {
                           if (text.empty()) throw std::invalid_argument("an empty range");
                           o.frame_range = text;
                       });
    app.add_flag("--overwrite", o.overwrite,
                 "A movie renders every frame, also those whose PNG exists (default: skipped)");
    app.add_flag("--keep-going", o.keep_going,
                 "A movie reports a bad frame and goes on; the job then exits 2");
    app.add_flag("--lenient", o.lenient,
                 "Tachyon scenes: skip unsupported keywords with a warning instead of failing");
    add_file_option(app, "-o,--output", "-o", o.output,
                    "Output PNG (8-bit sRGB); default <scene>.png; for a movie a pattern with the "
                    "frame number, frame-%04d.png (also --exr, --heatmap, --checkpoint)");
    add_file_option(app, "--exr", "--exr", o.exr_path,
                    "Also write the linear float image as OpenEXR");
    add_file_option(app, "--stats", "--stats", o.stats_path,
                    "Write a JSON report: times, rays by kind, threads");
    add_file_option(app, "--heatmap", "--heatmap", o.heatmap_path,
                    "Write the image with refined pixels in red");
    add_file_option(app, "--reference", "--reference", o.reference_path,
                    "Report RMSE, relative MSE and PSNR against this image (.exr: linear; "
                    ".png: 8-bit sRGB)");
    const Bounds side = image_side_bounds();
    add_integer_option(app, "--width", o.width, side,
                       "Override the scene's image width (default: the scene's)");
    add_integer_option(app, "--height", o.height, side,
                       "Override the scene's image height (default: the scene's)");
    add_integer_option(app, "--threads", o.threads, Bounds::closed(1, kMaxThreadsOption),
                       "Render threads (1 = serial); default: all usable cores");
    add_integer_option(app, "--tile-rows", o.tile_rows, side,
                       "Rows per tile (default: chosen from the image and the workers)");
    add_integer_option(app, "--tile-cols", o.tile_cols, side,
                       "Columns per tile (default: full-width bands)");
    add_checked_option(
        app, "--sampling", "--sampling",
        "naive (both adaptive parts off) or adaptive (both on); default: the scene's "
        "(adaptive, where it says nothing)",
        "naive|adaptive", [&o](const std::string& text) {
            read_word(text, {"naive", "adaptive"});
            o.sampling = text;
        });
    add_checked_option(app, "--quality", "--quality",
                       "Sample counts: draft (4 x 4), default (9 x 9) or final (16 x 16); "
                       "--spp and --shadow-samples override it",
                       "draft|default|final", [&o](const std::string& text) {
                           std::vector<std::string> names;
                           for (const QualityPreset& p : kQualityPresets) names.push_back(p.name);
                           o.quality = static_cast<int>(read_word(text, names));
                       });
    CLI::Option* hard = app.add_flag(
        "--hard-shadows", o.hard_shadows,
        "Area lights act as points at their centres: one shadow ray, no penumbra (the default "
        "for Tachyon .dat files)");
    CLI::Option* soft = app.add_flag(
        "--soft-shadows", o.soft_shadows,
        "Area lights cast sampled soft shadows, Tachyon's sphere lights too (the default for "
        "JSON scenes)");
    hard->excludes(soft);
    soft->excludes(hard);
    for_each_setting([&](const auto& f) {
        if (f.flag != nullptr) add_setting_option(app, o, f);
    });
    add_file_option(app, "--checkpoint", "--checkpoint", o.checkpoint_path,
                    "Append every finished tile to this file, so an interrupted render can resume");
    app.add_flag(
        "--resume", o.resume,
        "Render only the tiles the --checkpoint file lacks (a missing file starts afresh)");
    add_checked_option(app, "--preview-every", "--preview-every",
                       "Rewrite <output>.preview.png with the tiles done so far every SECONDS "
                       "(default 0: never)",
                       "SECONDS >= 0", [&o](const std::string& text) {
                           o.preview_every_seconds =
                               read_real_option(text, Bounds::at_least(0), DBL_MAX);
                       });
    app.add_flag("-v,--verbose", o.verbose, "Print the scene plan and settings");
    app.add_flag("-q,--quiet", o.quiet, "Print nothing but errors");
    app.footer(
        "The settings' defaults are those of a JSON scene that sets none; a scene's \"sampling\" "
        "block comes before them and these options override both. Tachyon (.dat) and AC3D (.ac) "
        "scenes start from Tachyon's look instead: hard shadows, and for .dat one ray per pixel "
        "unless the camera's ANTIALIASING asks for more. Off a terminal, progress is a plain line "
        "at least every " +
        std::string(kProgressSecondsVariable) + " seconds (default 10) and 1% of the frame apart.");
    app.callback([&o] {
        read_progress_interval(o);
        if (!o.frames_list.empty() && !o.scene_paths.empty()) {
            throw CLI::ValidationError("--frames",
                                       "scenes come from the list or from the command "
                                       "line, not both");
        }
    });
}

namespace {

// Every long name of `app`'s options, and each setting's JSON key as another name of its flag
// (a user who read the scene format types --aa-samples for --spp).
std::vector<KnownOptionName> known_option_names(const CLI::App& app) {
    std::vector<KnownOptionName> known;
    for (const CLI::Option* opt : app.get_options()) {
        for (const std::string& name : opt->get_lnames()) known.push_back({name, "--" + name});
    }
    for_each_setting([&](const auto& f) {
        if (f.flag == nullptr) return;
        std::string key = f.key;
        std::replace(key.begin(), key.end(), '_', '-');
        known.push_back({key, f.flag});
    });
    return known;
}

// "--sample: unknown option; did you mean --spp or --shadow-samples?" for the first argument
// CLI11 did not expect that looks like an option; empty when none does (a second scene file:
// CLI11's own message says it).
std::string unknown_option_message(const CLI::App& app) {
    for (const std::string& arg : app.remaining()) {
        if (arg.size() < 2 || arg[0] != '-') continue;
        const std::string name = arg.substr(0, arg.find('='));
        const std::string hint = suggestion_text(suggest_options(name, known_option_names(app)));
        return printable(name) + ": unknown option" + (hint.empty() ? "" : "; " + hint);
    }
    return "";
}

}  // namespace

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const char* program,
                                      bool speaking) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return speaking ? app.exit(e) : kExitOk;
    } catch (const CLI::ExtrasError& e) {
        if (speaking) {
            const std::string unknown = unknown_option_message(app);
            std::fprintf(stderr, "%s: %s\n", program,
                         unknown.empty() ? with_arguments_quoted(e.what(), argc, argv).c_str()
                                         : unknown.c_str());
        }
        return kExitBadInput;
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
    if (o.quality >= 0) apply_quality_preset(s, static_cast<std::size_t>(o.quality));
    if (o.hard_shadows) s.hard_shadows = true;
    if (o.soft_shadows) s.hard_shadows = false;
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
        // Named by the options given, as every other refused value is.
        const std::string flags = o.width > 0 && o.height > 0 ? "--width, --height"
                                  : o.width > 0               ? "--width"
                                                              : "--height";
        throw std::invalid_argument(flags + ": " + image_area_violation(scene.width, scene.height));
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
