// `aimbot reconstruct SCANS_DIR --out DIR`: fuses a folder of pc_*.pcd scans
// (io/scan_folder.hpp) into one coloured model. Writes DIR/model.ply (binary,
// coloured), DIR/poses.tum (refined T_world_camera per scan, stamps from the
// file names), DIR/poses_sequential.tum (before refinement) and
// DIR/reconstruction.json (per-scan registration results and fallbacks,
// pose-graph and colour-correction figures, timings).
#pragma once

#include <string>
#include <vector>

#include "aimbot/io/scan_folder.hpp"
#include "aimbot/stack/reconstruction.hpp"

namespace aimbot::tools {

struct ReconstructOutput {
  stack::ReconstructionResult result;
  std::vector<double> stamps_s;
  double seconds_read = 0.0, seconds_total = 0.0;
};

// Runs the pipeline on scans already read and writes the outputs to out_dir.
ReconstructOutput reconstruct_scans(std::vector<io::ScanFile> scans, const stack::ReconstructionOptions& options,
                                    const std::string& out_dir);

struct ReconstructCommandOptions {
  std::string scans_dir, out_dir, config_path, method, target;
  bool no_refine = false, no_colour = false;
};
// Exit status 0; InputError for bad input (exit 2 in main).
int reconstruct_command(const ReconstructCommandOptions& o);

}  // namespace aimbot::tools
