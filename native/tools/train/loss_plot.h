// Loss-curve PNG from a train.jsonl, log scale: training loss per logged step (light blue) and
// its moving average (dark blue), validation loss per epoch (red). Grid lines at 1, 2, 5 x 10^k
// (darker at powers of ten), labelled, with step ticks and a legend (sinc::RgbImage).
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace sinc_tools {
void write_loss_curve(const std::string& jsonl_path, const std::string& png_path);
// Several runs' training losses (label, train.jsonl) on one chart by step and one by wall-clock
// seconds: e.g. one process beside a data-parallel job on the same data.
void write_loss_comparison(const std::vector<std::pair<std::string, std::string>>& runs, const std::string& png_path);
}
