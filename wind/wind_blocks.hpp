#pragma once
// Block statistics and wind classes of a wind series (docs/wind-data.md):
// the series is cut into blocks of blockS seconds from t = 0; each block gets
// its RMS horizontal speed (the classification quantity), mean speed, vector
// mean direction, turbulence intensity and valid fraction; blocks with too
// many missing samples are rejected; full valid blocks are assigned to classes
// of classStepMs width and one representative block is chosen per class.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "wind/wind_series.hpp"

namespace boresight::wind {

struct BlockOptions {
    double blockS = 1000.0;           ///< block length, s
    double classStepMs = 1.0;         ///< class width, m/s
    double maxMissingFraction = 0.05; ///< a block with more missing samples than this fraction is rejected
};

enum class BlockStatus { Classified, Rejected, Partial };

/// Statistics of one block. Horizontal speed U_h(t) = sqrt(u^2 + v^2); the
/// statistics use the valid (non-missing) samples only.
struct BlockStats {
    std::size_t index = 0;
    std::size_t firstSample = 0, samples = 0;
    double startS = 0, durationS = 0;  ///< s from the series start; samples / rate
    std::string startTime;            ///< source time of the block start
    std::size_t validSamples = 0, missingSamples = 0, interpolatedSamples = 0, spikeSamples = 0;
    double validFraction = 0;         ///< validSamples / samples
    double rmsSpeedMs = 0;            ///< sqrt(mean(u^2 + v^2)), m/s (classification quantity)
    double meanSpeedMs = 0;           ///< mean(U_h), m/s
    double vectorMeanSpeedMs = 0;     ///< |(mean u, mean v)|, m/s
    double sigmaSpeedMs = 0;          ///< standard deviation of U_h (population, 1/N), m/s
    double turbulenceIntensity = 0;   ///< sigmaSpeedMs / meanSpeedMs (0 if the mean speed is 0)
    double meanDirectionRad = 0;      ///< direction the mean wind comes FROM, clockwise from +y seen from
                                      ///< above (meteorological if x = east, y = north), in [0, 2 pi)
    double meanU = 0, meanV = 0, meanW = 0;  ///< m/s
    double sigmaU = 0, sigmaV = 0, sigmaW = 0;  ///< component standard deviations (1/N), m/s
    BlockStatus status = BlockStatus::Partial;
    std::string reason;               ///< why Rejected or Partial ("" if Classified)
    int classIndex = -1;              ///< class k: rmsSpeed in [k*step, (k+1)*step); -1 if not classified
};

/// One class: rms speed in [lowMs, highMs), labelled by its centre.
struct WindClass {
    int index = 0;
    double lowMs = 0, highMs = 0, centreMs = 0;
    std::vector<std::size_t> blocks;   ///< classified blocks in this class, in time order
    std::size_t representative = 0;   ///< the block whose rmsSpeed is closest to centreMs; ties: larger
                                       ///< valid fraction, then fewer interpolated samples, then earlier
};

struct BlockCatalog {
    BlockOptions options;
    std::vector<BlockStats> blocks;
    std::vector<WindClass> classes;    ///< only classes with at least one block, ascending
};

/// Statistics of samples [first, first + count) of the series (status and
/// class are left for the caller). Throws RunError if the range is invalid.
BlockStats calcBlockStats(const WindSeries& series, std::size_t first, std::size_t count);

/// Blocks and classes of a series. A final block shorter than blockS is
/// reported with status Partial and not classified. Throws InputError for
/// non-positive block length or class step, or maxMissingFraction outside [0, 1].
BlockCatalog calcBlockCatalog(const WindSeries& series, const BlockOptions& options);

/// Class index of an RMS speed: floor(rms / step), where a value within a
/// relative 1e-12 below a boundary counts as on it (rounding of exact values).
int findClassIndex(double rmsSpeedMs, double classStepMs);

/// Readable table of the blocks and classes (for the terminal).
std::string formatBlockTable(const WindSeries& series, const BlockCatalog& catalog);

/// The catalog as JSON (schema "boresight.wind-catalog/1", docs/wind-data.md);
/// sources lists each file with its SHA-256.
nlohmann::json catalogToJson(const WindSeries& series, const BlockCatalog& catalog);

/// A block rescaled to another speed by f L / U similarity (docs/wind-data.md,
/// 4.1): u, v, w multiplied by `speedRatio` = U2 / U1 and time divided by it
/// (t_i / r, rate r times higher), so that f S(f) / sigma^2 as a function of
/// f L / U is unchanged: the eddies keep their size and pass r times faster.
/// Throws InputError("", "rescale", ...) unless 0 < speedRatio <= 100 (finite).
WindSeries calcRescaledSeries(const WindSeries& series, double speedRatio);

}  // namespace boresight::wind
