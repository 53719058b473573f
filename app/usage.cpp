#include "app/usage.h"

namespace scout::usage {

const char* const kUsage =
    "usage: scoutsim <command> [options]\n"
    "\n"
    "commands:\n"
    "  run SCENARIO      run a scenario, write log.csv and summary.json\n"
    "  bench SCENARIO    time a scenario without writing files\n"
    "  check SCENARIO    load the scenario, model and controller, run nothing\n"
    "  stance SCENARIO   compare one simulated stance with the analytic model\n"
    "  stability SCENARIO\n"
    "                    the gait's return map: fixed point, eigenvalues, stable or not\n"
    "  plot DIR [DIR...] draw a run's log.csv as PNG figures, or overlay runs\n"
    "  view DIR          write DIR/view.html, a page that replays the run in a browser\n"
    "  reference model|scenario\n"
    "                    print every field of a model or scenario file (Markdown)\n"
    "  bench-render SCENARIO\n"
    "                    time a run's offscreen frames (frames per second)\n"
    "  help [COMMAND]    show help\n"
    "\n"
    "Run 'scoutsim <command> --help' for a command's options.\n";

const char* const kRunUsage =
    "usage: scoutsim run SCENARIO [--out DIR] [--set NAME=VALUE ...] [--duration S] [--quiet]\n"
    "           [--frames DIR] [--fps N] [--size WxH] [--camera MODE] [--video FILE] [--view]\n"
    "\n"
    "Runs SCENARIO (a Lua file, e.g. examples/bound_open_loop.lua) and writes\n"
    "DIR/log.csv (one row per control tick) and DIR/summary.json, then prints a summary.\n"
    "\n"
    "  --out DIR          output directory (default out/<scenario name>)\n"
    "  --set NAME=VALUE   change a setting before the run; NAME is a controller\n"
    "                     parameter (params.NAME or NAME), duration_s, physics_dt_s,\n"
    "                     log_rate_hz, friction, native.motor_model,\n"
    "                     native.slip_prevention, native.slip_safety, or a gait\n"
    "                     failure setting: failure.stop_after_s (default 0.5; -1\n"
    "                     runs on to the end), failure.detect (docs/scenarios.md),\n"
    "                     or a model value: model.body.mass_kg=25,\n"
    "                     model.legs.back.spring.pretension_n=150\n"
    "  --duration S       simulated seconds (same as --set duration_s=S)\n"
    "  --quiet            print nothing but errors\n"
    "  --view             write DIR/view.html at the end, as 'scoutsim view DIR'\n"
    "\n"
    "Frames, rendered offscreen (docs/visualisation.md); they do not change the run:\n"
    "  --frames DIR       write a PNG per frame, DIR/frame_00000.png, ...\n"
    "  --fps N            frames per simulated second (default 30)\n"
    "  --size WxH         frame size in pixels (default 640x480)\n"
    "  --camera MODE      follow (default: from the side, tracking the robot), side\n"
    "                     (orthographic), top, or fixed (stands where the run starts)\n"
    "  --no-overlay       leave out the time/speed panel and the distance labels\n"
    "  --overwrite        replace the frame_*.png files a --frames folder holds\n"
    "                     (without it such a folder is refused)\n"
    "  --video FILE       assemble the frames into FILE (e.g. run.mp4) with ffmpeg;\n"
    "                     frames go to DIR/frames unless --frames is given\n"
    "\n"
    "Exit status: 0 the run finished (see 'crashed' in the summary), 1 the run stopped\n"
    "on an error (log kept up to then), 2 bad usage, 3 a file could not be loaded or\n"
    "written (or --video without ffmpeg installed). Ctrl-C stops the run cleanly (log and\n"
    "summary kept up to then), then scoutsim ends by that signal (the shell shows 130).\n";

const char* const kViewUsage =
    "usage: scoutsim view DIR [--quiet]\n"
    "\n"
    "Writes DIR/view.html from the run in DIR (log.csv, model.json, summary.json): one\n"
    "self-contained page, opened from the file system in Chromium or Firefox, that plays\n"
    "the run: the robot from the side (planar models) or in 3D (drag to turn, wheel to\n"
    "zoom), a scrub bar, play/pause and playback speed, and pitch, speed, leg angles,\n"
    "torques and each leg's phase, slips and clipped torques against time with a cursor\n"
    "that follows. The page's address seeks: view.html#t=2.5&play=0 (also speed=, view=\n"
    "side or 3d, until=). docs/visualisation.md has more.\n"
    "\n"
    "Exit status: 0 written, 2 bad usage, 3 no such folder, no log or model.json in it,\n"
    "or a damaged log (the message names the file and line).\n";

const char* const kBenchUsage =
    "usage: scoutsim bench SCENARIO [--repeat N] [--duration S] [--set NAME=VALUE ...]\n"
    "\n"
    "Runs SCENARIO N times (default 5) writing nothing, and prints the median real-time\n"
    "factor, the cost per control tick, and the share of it spent in the Lua controller.\n";

const char* const kBenchRenderUsage =
    "usage: scoutsim bench-render SCENARIO [--duration S] [--fps N] [--size WxH]\n"
    "                             [--camera MODE] [--frames DIR] [--set NAME=VALUE ...]\n"
    "\n"
    "Runs SCENARIO (default 2 s) rendering frames (default 60 per simulated second,\n"
    "640x480, follow camera) into DIR (default a scratch directory, removed after) and\n"
    "prints the frames per second of the frame pipeline: drawing, PNG encoding and\n"
    "writing, without the simulation's own time.\n";

const char* const kCheckUsage =
    "usage: scoutsim check SCENARIO [--set NAME=VALUE ...]\n"
    "\n"
    "Loads SCENARIO, its model and its controller and reports the first problem found.\n";

const char* const kStanceUsage =
    "usage: scoutsim stance SCENARIO [--leg NAME] [--after S] [--out DIR] [--set NAME=VALUE ...]\n"
    "\n"
    "Runs SCENARIO (a planar model), takes the first stance of leg NAME (default back)\n"
    "that starts at or after S seconds (default 5) with every other toe in the air, and\n"
    "compares it with the analytic stance model of the thesis's section 2.3.1 (a body on a\n"
    "massless leg pinned at the toe), started from the simulated state and driven by the\n"
    "hip torque the simulation applied (Figs. 2-4 to 2-6). Prints the largest errors in\n"
    "percent of the thesis's full scales and writes DIR/stance.csv (default\n"
    "out/<scenario name>), both trajectories tick by tick. The flight right after the\n"
    "stance is compared with a projectile (Figs. 2-7 to 2-9). docs/analytic.md has the\n"
    "model.\n"
    "\n"
    "Exit status: 0 compared, 1 no such stance in the run or the run stopped on an\n"
    "error (what was compared is still printed), 2 bad usage (a 3D model, no such\n"
    "leg), 3 a file could not be loaded or written.\n";

}  // namespace scout::usage
