#pragma once
// nacre-bench's quality knobs (docs/quality-knobs.md): for each setting of a knob, the scene rendered
// through render::Renderer (the frame nacre-shot renders), its frame time, the preprocessing it costs
// where the knob changes any, its memory where that changes, and its radiance error against a
// reference (the knob's highest setting, or a brute-force integral where the engine has one).
// Printed as one table per knob, written as CSV rows "knob:<name>=<value>" and plotted as one SVG
// panel per knob (error, log scale, against time).

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace nacre::bench {

struct Summary {
    double median = 0.0, min = 0.0, max = 0.0;
};
Summary summarize(std::vector<double> values);
std::string cell(const Summary& s); // "median (min-max)", one decimal

// The knob columns nacre-bench's CSV header ends with (after the scene columns); a scene row leaves
// them empty.
inline constexpr const char* KNOB_CSV_COLUMNS =
    "preprocess_ms,time_ms,max_error,mean_error,relative_mean_error,bytes,triangles,reference";
inline constexpr int KNOB_CSV_COLUMN_COUNT = 8;

struct KnobRow {
    std::string value;                      // the setting, as printed and in "knob:<name>=<value>"
    Summary frame;                          // frame ms over the measured frames
    std::optional<double> preprocessMs;     // where the knob changes preprocessing
    double maxError = 0.0, meanError = 0.0; // radiance, per channel, over covered pixels
    double relativeMeanError = 0.0;         // sum |error| / sum reference
    std::optional<double> bytes;            // GPU memory the knob changes (cube, vertex buffers)
    std::optional<double> triangles;
    std::optional<double> lightsPerPixel;
    bool reference = false; // this row is the reference (its error is 0 by construction)
    // The plot's time: frame median, plus the preprocessing where the knob has it.
    double timeMs() const { return frame.median + preprocessMs.value_or(0.0); }
};

struct KnobTable {
    std::string name;  // CSV key: light_cutoff, sh_order, sh_window, prefilter_samples, ...
    std::string title; // what is rendered, at what size, against what
    std::vector<KnobRow> rows;
};

struct KnobOptions {
    int width = 1280, height = 720;        // the bench's --size: the light cut-off knob
    int knobWidth = 640, knobHeight = 360; // every other knob (the SH sphere: knobHeight squared)
    int frames = 5;
    std::filesystem::path source;       // the repository (assets/)
    std::filesystem::path sharedAssets; // NACRE_SHARED_ASSETS (gltf/, hdr/)
    int maxSubdivision = 5;
    std::vector<std::string> only; // knob groups to run; empty: all (see KNOB_GROUPS)
};

// The groups --knobs selects from: cutoff, sh, prefilter, anisotropy, subdivision, antialiasing.
inline constexpr const char* KNOB_GROUPS = "cutoff,sh,prefilter,anisotropy,subdivision,antialiasing";

// Needs a current GL context. Prints each table to `out` as it is measured and, when `csv` is given,
// its rows; a knob whose assets are absent is skipped with a message on `err`.
std::vector<KnobTable> runKnobs(const KnobOptions& options, std::ostream& out, std::ostream& err,
                                std::ostream* csv);

// One panel per table: max error (filled) and mean error (hollow), log scale, against time.
void writeKnobPlot(const std::filesystem::path& file, const std::vector<KnobTable>& tables);

} // namespace nacre::bench
