// What fastrt and fastrt-mpi share around the render itself: loading and checking the job
// before any pixel is traced, and writing the results after.
#pragma once

#include <string>

#include "app/cli_options.h"
#include "app/exit_codes.h"
#include "common/base/staged_outputs.h"
#include "common/image/film.h"
#include "common/image/image_io.h"
#include "common/image/image_metrics.h"
#include "common/image/row_assembler.h"
#include "common/scene/scene.h"
#include "master/frame_job.h"
#include "master/tile_scheduler.h"

namespace fastrt {

struct PreparedRender {
    Scene scene;  // validated; size overrides applied; `settings` are the effective settings
    std::string scene_name;
    std::string png_path;
    Image reference;               // --reference, read and size-checked before rendering
    bool reference_srgb8 = false;  // a PNG reference: compare as 8-bit sRGB codes

    // The scene, for a RenderContext to keep (its camera-relative copy is the only one then):
    // `scene` is left with its image size and settings, which the reports read, and none of
    // its per-primitive data.
    Scene take_scene();
};

// The render's error against --reference (rmse etc.; call only when a reference was given).
ImageError reference_error(const PreparedRender& job, const Image& rendered);

// Loads the scene (or the default), applies the command line, and checks every output path
// (image, float image, stats, heat map, checkpoint) before rendering: each writable, and no
// two of the run's files, inputs included, the same file (app/output_paths.h). Throws SceneError,
// ImageIoError or std::invalid_argument with a one-line message.
PreparedRender prepare_render(const CliOptions& options);

// The FrameJob options the command line asks for. `default_shape` is the tile geometry when
// neither --tile-rows nor --tile-cols is given; --tile-rows alone means full-width bands.
FrameJobOptions frame_job_options(const CliOptions& options, const TileShape& default_shape,
                                  const char* program = "fastrt");

// PNG, then the optional EXR and heat map, each complete under its temporary name in
// `outputs`; the caller adds the stats and commits them all (docs/robustness.md, "Class 9").
void stage_images(const CliOptions& options, const PreparedRender& job, const Film& film,
                  StagedOutputs& outputs);

// True when the PNG is the run's only use of the whole image, so that fastrt and fastrt-mpi's
// master can encode it as the rows arrive (StreamedPng) instead of holding the film to the
// end: no --exr, --reference, --heatmap, --preview-every, --checkpoint or --resume (--stats
// needs only counters).
bool can_stream_png(const CliOptions& options);

// The PNG written while the frame renders: finished tiles go through a RowAssembler into a
// PngStreamWriter, so only the rows being assembled are held, not the 13-byte-a-pixel film.
// The bytes are those stage_images writes from the film. Until finish(), the output path is
// untouched; destroyed unfinished (an error), it leaves no file behind.
class StreamedPng : public TileSink {
  public:
    StreamedPng(const std::string& path, int width, int height);

    // A tile of linear pixels, or one whose rows a worker encoded (TileResult::png_pieces); a
    // frame's tiles come all one way or all the other (std::logic_error otherwise).
    void add_tile(const TileResult& result) override;

    // After the last tile: the PNG is complete under its temporary name in `outputs`.
    void finish(StagedOutputs& outputs) { writer_.finish_staged(outputs); }

    // An interrupted render: the rows done so far, black below, become the preview at
    // `preview_path` (the image the film path's preview shows); the output path stays
    // untouched. A failure is a warning on stderr, as for the film path's preview.
    void finish_as_preview(const std::string& preview_path);

  private:
    PngStreamWriter writer_;
    RowAssembler rows_;
    PngPieceAssembler pieces_;
};

}  // namespace fastrt
