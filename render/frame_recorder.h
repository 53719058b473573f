// Frames of a run: hooked into RunOptions::on_tick, it renders the robot whenever
// simulated time reaches the next frame time and writes DIR/frame_00000.png, ...
// It only reads the simulator, so a run's log is the same with or without frames.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "engine/simulator.h"
#include "render/camera.h"
#include "render/image.h"

namespace scout::render {

struct FrameOptions {
  std::string dir;                // created if missing
  bool overwrite = false;         // old frame_*.png in dir are removed; else refused
  double fps = 30;                // frames per simulated second, 0 < fps <= 1000
  int width = 640, height = 480;  // px
  CameraMode camera = CameraMode::follow;
  bool overlay = true;  // time, speed and pitch in a corner, distance labels
  int png_level = 1;    // zlib level 0..9
  // When set and true, a frame due is not drawn and one being drawn is dropped: a
  // 4096 x 4096 frame takes about a second, and a stop request must not wait for it.
  const std::atomic<bool>* stop_requested = nullptr;
};

// Parses "WxH" (each 16..4096); false with a message in `error`.
bool parse_size(const std::string& text, int& width, int& height, std::string& error);

// Where the wall time of the frames went, s.
struct FrameTiming {
  double render_s = 0;  // OpenGL drawing and reading the pixels back
  double encode_s = 0;  // overlay and PNG compression
  double write_s = 0;   // writing the files
  double total_s() const { return render_s + encode_s + write_s; }
};

class FrameRecorder {
 public:
  // Checks the options and creates the directory; throws Error naming the flag
  // or the directory.
  explicit FrameRecorder(const FrameOptions& options);
  ~FrameRecorder();

  // For RunOptions::on_tick.
  void on_tick(const Simulator& sim);

  // The picture of the simulator as it stands now, as a frame would show it.
  void render(const Simulator& sim, Image& out);

  // The camera the latest frame was rendered with.
  const Camera& camera() const;

  int frames_written() const;
  std::string frame_path(int index) const;
  const FrameTiming& timing() const;
  const FrameOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scout::render
