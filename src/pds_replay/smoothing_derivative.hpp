// Savitzky-Golay smoothing and first derivative for possibly uneven, possibly gappy sampling.
//
// Method: for each sample t_i, fit a polynomial of degree poly_order by least squares to the valid
// (finite) samples with |t_j - t_i| <= window_s / 2, and evaluate the fit and its slope at t_i.
// With even sampling and no gaps this is exactly the classic Savitzky-Golay filter; with uneven
// sampling the fit simply uses the actual times. Near the first and last valid sample the window is
// not clipped but shifted inward to keep its full width (a one-sided window of window_s, the same
// idea as the "interp" end mode of common SG implementations): clipping would halve the samples
// exactly where a slope is hardest to estimate.
//
// NaN input samples are skipped in every fit and give NaN output at their own time (a missing
// measurement is not invented). A window holding fewer than poly_order + 2 valid samples gives NaN
// (at least one sample more than the polynomial's coefficients, so the fit averages noise).
//
// Default window, 0.5 s: drop-record INS data arrives at 50 Hz with noise, so 0.5 s is ~25 samples
// per fit, which divides the white-noise slope error of a central difference by ~25 while staying
// short against the ~1-2 s over which a staging event changes the flight path. The price is a
// small attenuation of fast slopes: for a sinusoid of angular frequency w the slope is scaled by
// about 1 - (w * window_s)^2 / 40 (quadratic and linear fits give the same centred slope; cubic
// would remove that term): 1.5 % at a 4 s period, 6 % at 2 s.
#pragma once

#include <vector>

namespace pds::replay {

inline constexpr double kDefaultSmoothingWindow_s = 0.5;
inline constexpr int kDefaultSmoothingOrder = 2;
inline constexpr int kMaxSmoothingOrder = 6;

struct SmoothedSeries {
  std::vector<double> value;       // fitted value at each t_s, unit of y
  std::vector<double> derivative;  // fitted slope dy/dt at each t_s, unit of y per second
};

// t_s must be finite and strictly increasing and as long as y; window_s > 0; 1 <= poly_order <=
// kMaxSmoothingOrder. Throws std::invalid_argument otherwise.
SmoothedSeries smoothAndDifferentiate(const std::vector<double>& t_s, const std::vector<double>& y,
                                      double window_s = kDefaultSmoothingWindow_s,
                                      int poly_order = kDefaultSmoothingOrder);
// The same into `out`, reusing its storage.
void smoothAndDifferentiate(const std::vector<double>& t_s, const std::vector<double>& y, double window_s,
                            int poly_order, SmoothedSeries& out);

}  // namespace pds::replay
