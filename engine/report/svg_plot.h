// One x-y plot as SVG: axes, ticks at round numbers with labels, axis titles, one path per series
// (decimated, broken at non-finite values), optional point markers, and a legend.
#pragma once

#include <string>
#include <vector>

namespace kestrel {

struct PlotSeries {
    std::string label;            // the legend entry (e.g. the file it comes from)
    std::vector<double> x, y;     // same length; non-finite values are gaps
    bool markers = false;         // a marker at each point (batch plots: one point per flight)
    std::vector<bool> failed;     // with markers: this point's flight failed (a cross, drawn at the
                                  // bottom of the plot when its y is not finite); empty: none failed
};

struct PlotSpec {
    std::string title;
    std::string x_title, y_title;  // with their units, e.g. "time [s]"
    std::vector<PlotSeries> series;
    int width = 760;
    int plot_height = 260;         // the plotting area; the legend adds a line per series below
    bool standalone = false;       // a file of its own: XML declaration and the SVG namespace
};

// Series i is drawn in colour i and dash pattern i (both cycling), so that a run and its references
// differ also in grey. Every text is escaped (escape_markup). The element classes name the parts for
// tests and styles: plot, axis, tick, tick-label, axis-title, plot-title, series, marker,
// marker-failed, legend, legend-entry.
std::string render_svg(const PlotSpec& spec);

// The colour and dash pattern of series i, as render_svg draws it ("" is solid).
const char* series_colour(std::size_t i);
const char* series_dash(std::size_t i);

} // namespace kestrel
