// Zero-phase Butterworth low-pass (EN 50318: 4th order, 20 Hz, forward and backward).
// The filter is the bilinear transform (pre-warped) of the analogue Butterworth, as a cascade of
// second-order sections; edges are padded by odd reflection and each pass starts from the
// steady state of its first sample, as SciPy's filtfilt does.
#pragma once

#include <vector>

namespace catenaria::post {

// order must be even (2, 4, 6, …). fs: sampling rate (Hz), fc: cut-off (Hz) < fs/2.
std::vector<double> lowpassZeroPhase(const std::vector<double>& x, double fs, double fc,
                                     int order = 4);

}  // namespace catenaria::post
