// Loss-curve PNG from a train.jsonl, log scale: training loss per logged step (light blue) and
// its moving average (dark blue), validation loss per epoch (red). Grid lines at 1, 2, 5 x 10^k
// (darker at powers of ten), labelled, with step ticks and a legend (sinc::RgbImage).
#pragma once
#include <string>

namespace sinc_tools {
void write_loss_curve(const std::string& jsonl_path, const std::string& png_path);
}
