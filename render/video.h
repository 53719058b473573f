// Turns a folder of frames into a video with ffmpeg, when ffmpeg is installed.
#pragma once

#include <atomic>
#include <string>

namespace scout::render {

// Throws Error unless ffmpeg is on PATH: --video checks this before a run.
void require_ffmpeg();

// Encodes DIR/frame_%05d.png at `fps` into `file` (H.264 in MP4 for .mp4). Throws
// Error when ffmpeg is not installed or fails. False, with no file written, when
// `stop` turned true before ffmpeg finished (Ctrl-C).
bool assemble_video(const std::string& frames_dir, double fps, const std::string& file,
                    const std::atomic<bool>* stop = nullptr);

}  // namespace scout::render
