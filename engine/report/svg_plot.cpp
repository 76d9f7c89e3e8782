#include "report/svg_plot.h"

#include "report/decimate.h"
#include "report/markup.h"
#include "report/nice_ticks.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kestrel {

namespace {

constexpr double margin_left = 80, margin_right = 24, margin_top = 30, margin_bottom = 48;
constexpr double legend_line = 18;
constexpr const char* font = "font-family=\"sans-serif\"";

struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v)
    {
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
};

// Maps data to pixels inside the plotting area.
struct Frame {
    double left, top, width, height;
    Ticks xt, yt;
    double px(double x) const { return left + (x - xt.lo) / (xt.hi - xt.lo) * width; }
    double py(double y) const { return top + height - (y - yt.lo) / (yt.hi - yt.lo) * height; }
};

void axes(std::string& s, const Frame& f, const PlotSpec& spec)
{
    const std::string bottom = coord(f.top + f.height), right = coord(f.left + f.width);
    s += "<rect x=\"" + coord(f.left) + "\" y=\"" + coord(f.top) + "\" width=\"" + coord(f.width) + "\" height=\"" +
         coord(f.height) + "\" fill=\"#ffffff\" stroke=\"none\"/>\n";
    s += "<g class=\"grid\" stroke=\"#e4e4e4\" stroke-width=\"1\">";
    for (double v : f.xt.values)
        s += "<line x1=\"" + coord(f.px(v)) + "\" y1=\"" + coord(f.top) + "\" x2=\"" + coord(f.px(v)) + "\" y2=\"" +
             bottom + "\"/>";
    for (double v : f.yt.values)
        s += "<line x1=\"" + coord(f.left) + "\" y1=\"" + coord(f.py(v)) + "\" x2=\"" + right + "\" y2=\"" +
             coord(f.py(v)) + "\"/>";
    s += "</g>\n<g class=\"axes\" stroke=\"#333333\" stroke-width=\"1\">";
    s += "<line class=\"axis x-axis\" x1=\"" + coord(f.left) + "\" y1=\"" + bottom + "\" x2=\"" + right + "\" y2=\"" +
         bottom + "\"/>";
    s += "<line class=\"axis y-axis\" x1=\"" + coord(f.left) + "\" y1=\"" + coord(f.top) + "\" x2=\"" + coord(f.left) +
         "\" y2=\"" + bottom + "\"/>";
    for (double v : f.xt.values)
        s += "<line class=\"tick\" x1=\"" + coord(f.px(v)) + "\" y1=\"" + bottom + "\" x2=\"" + coord(f.px(v)) +
             "\" y2=\"" + coord(f.top + f.height + 5) + "\"/>";
    for (double v : f.yt.values)
        s += "<line class=\"tick\" x1=\"" + coord(f.left - 5) + "\" y1=\"" + coord(f.py(v)) + "\" x2=\"" +
             coord(f.left) + "\" y2=\"" + coord(f.py(v)) + "\"/>";
    s += "</g>\n<g class=\"tick-labels\" " + std::string(font) + " font-size=\"11\" fill=\"#333333\">";
    for (double v : f.xt.values)
        s += "<text class=\"tick-label\" x=\"" + coord(f.px(v)) + "\" y=\"" + coord(f.top + f.height + 17) +
             "\" text-anchor=\"middle\">" + escape_markup(tick_label(v, f.xt.step)) + "</text>";
    for (double v : f.yt.values)
        s += "<text class=\"tick-label\" x=\"" + coord(f.left - 8) + "\" y=\"" + coord(f.py(v) + 4) +
             "\" text-anchor=\"end\">" + escape_markup(tick_label(v, f.yt.step)) + "</text>";
    s += "</g>\n";
    s += "<text class=\"axis-title x-title\" x=\"" + coord(f.left + f.width / 2) + "\" y=\"" +
         coord(f.top + f.height + 36) + "\" text-anchor=\"middle\" " + font + " font-size=\"12\" fill=\"#111111\">" +
         escape_markup(spec.x_title) + "</text>\n";
    const double yx = 16, yy = f.top + f.height / 2;
    s += "<text class=\"axis-title y-title\" x=\"" + coord(yx) + "\" y=\"" + coord(yy) + "\" transform=\"rotate(-90 " +
         coord(yx) + " " + coord(yy) + ")\" text-anchor=\"middle\" " + font + " font-size=\"12\" fill=\"#111111\">" +
         escape_markup(spec.y_title) + "</text>\n";
    s += "<text class=\"plot-title\" x=\"" + coord(f.left) + "\" y=\"18\" " + font +
         " font-size=\"13\" font-weight=\"bold\" fill=\"#111111\">" + escape_markup(spec.title) + "</text>\n";
}

std::string cross(double x, double y, const char* colour)
{
    const double r = 4.5;
    return "<path class=\"marker-failed\" d=\"M" + coord(x - r) + "," + coord(y - r) + "L" + coord(x + r) + "," +
           coord(y + r) + "M" + coord(x - r) + "," + coord(y + r) + "L" + coord(x + r) + "," + coord(y - r) +
           "\" stroke=\"" + colour + "\" stroke-width=\"2\" fill=\"none\"/>";
}

void series(std::string& s, const Frame& f, const PlotSeries& ser, std::size_t i)
{
    std::string d;
    const int columns = std::max(1, static_cast<int>(f.width));
    // The line joins the flights that flew: a failed flight's value (a crash's end time, say) is no
    // point of the trend, so the line breaks there and only its cross shows.
    std::vector<double> line_y = ser.y;
    for (std::size_t k = 0; k < std::min(line_y.size(), ser.failed.size()); ++k)
        if (ser.failed[k])
            line_y[k] = std::numeric_limits<double>::quiet_NaN();
    for (const auto& run : decimate(ser.x, line_y, f.xt.lo, f.xt.hi, columns)) {
        char op = 'M';
        for (const PlotPoint& p : run) {
            d += op + coord(f.px(p.x)) + "," + coord(f.py(p.y));
            op = 'L';
        }
        if (run.size() == 1)  // a lone point between gaps still shows, as a dot
            d += "h0.1";
    }
    const std::string dash = series_dash(i);
    s += "<path class=\"series\" data-series=\"" + std::to_string(i) + "\" d=\"" + d + "\" fill=\"none\" stroke=\"" +
         series_colour(i) + "\" stroke-width=\"1.6\" stroke-linejoin=\"round\" stroke-linecap=\"round\"" +
         (dash.empty() ? std::string() : " stroke-dasharray=\"" + dash + "\"") + "/>\n";
    if (!ser.markers)
        return;
    for (std::size_t k = 0; k < std::min(ser.x.size(), ser.y.size()); ++k) {
        if (!std::isfinite(ser.x[k]))
            continue;
        const bool failed = k < ser.failed.size() && ser.failed[k];
        if (failed)
            s += cross(f.px(ser.x[k]), std::isfinite(ser.y[k]) ? f.py(ser.y[k]) : f.top + f.height - 6, "#d62728");
        else if (std::isfinite(ser.y[k]))
            s += "<circle class=\"marker\" cx=\"" + coord(f.px(ser.x[k])) + "\" cy=\"" + coord(f.py(ser.y[k])) +
                 "\" r=\"3.5\" fill=\"" + series_colour(i) + "\"/>";
    }
    s += "\n";
}

void legend(std::string& s, const PlotSpec& spec, double top, double left)
{
    s += "<g class=\"legend\" " + std::string(font) + " font-size=\"12\" fill=\"#111111\">\n";
    for (std::size_t i = 0; i < spec.series.size(); ++i) {
        const double y = top + legend_line * static_cast<double>(i);
        const std::string dash = series_dash(i);
        s += "<g class=\"legend-entry\"><line x1=\"" + coord(left) + "\" y1=\"" + coord(y) + "\" x2=\"" +
             coord(left + 34) + "\" y2=\"" + coord(y) + "\" stroke=\"" + series_colour(i) + "\" stroke-width=\"2\"" +
             (dash.empty() ? std::string() : " stroke-dasharray=\"" + dash + "\"") + "/><text x=\"" +
             coord(left + 42) + "\" y=\"" + coord(y + 4) + "\">" + escape_markup(spec.series[i].label) +
             "</text></g>\n";
    }
    bool any_failed = false;
    for (const auto& ser : spec.series)
        any_failed = any_failed || std::find(ser.failed.begin(), ser.failed.end(), true) != ser.failed.end();
    if (any_failed) {
        const double y = top + legend_line * static_cast<double>(spec.series.size());
        s += "<g class=\"legend-entry\">" + cross(left + 17, y, "#d62728") + "<text x=\"" + coord(left + 42) +
             "\" y=\"" + coord(y + 4) + "\">failed flight (at the bottom when it has no value)</text></g>\n";
    }
    s += "</g>\n";
}

} // namespace

const char* series_colour(std::size_t i)
{
    static constexpr const char* colours[] = {"#1f5fb4", "#e0600b", "#2a9d3a", "#8c3fb0", "#a05a2c", "#d4388f"};
    return colours[i % std::size(colours)];
}

const char* series_dash(std::size_t i)
{
    static constexpr const char* dashes[] = {"", "7 4", "2 3", "10 3 2 3", "4 2", "1 4"};
    return dashes[i % std::size(dashes)];
}

std::string render_svg(const PlotSpec& spec)
{
    Range xr, yr;
    for (const auto& ser : spec.series) {
        for (double v : ser.x)
            xr.add(v);
        for (std::size_t k = 0; k < std::min(ser.x.size(), ser.y.size()); ++k)
            if (std::isfinite(ser.x[k]))
                yr.add(ser.y[k]);
    }
    Frame f{margin_left, margin_top, spec.width - margin_left - margin_right, static_cast<double>(spec.plot_height),
            nice_ticks(xr.lo, xr.hi, 8), nice_ticks(yr.lo, yr.hi, 6)};
    bool any_failed = false;
    for (const auto& ser : spec.series)
        any_failed = any_failed || std::find(ser.failed.begin(), ser.failed.end(), true) != ser.failed.end();
    const double legend_top = margin_top + spec.plot_height + margin_bottom + 4;
    const std::size_t entries = spec.series.size() + (any_failed ? 1 : 0);
    const int height = static_cast<int>(legend_top + legend_line * static_cast<double>(entries) + 4);
    const std::string w = std::to_string(spec.width), h = std::to_string(height);

    std::string s;
    if (spec.standalone)
        s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    s += "<svg class=\"plot\" ";
    if (spec.standalone)
        s += "xmlns=\"http://www.w3.org/2000/svg\" ";
    s += "width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\" role=\"img\">\n";
    s += "<title>" + escape_markup(spec.title) + "</title>\n";
    s += "<rect class=\"background\" width=\"" + w + "\" height=\"" + h + "\" fill=\"#fafafa\"/>\n";
    axes(s, f, spec);
    if (!(yr.lo <= yr.hi))
        s += "<text class=\"no-data\" x=\"" + coord(f.left + f.width / 2) + "\" y=\"" + coord(f.top + f.height / 2) +
             "\" text-anchor=\"middle\" " + font + " font-size=\"12\" fill=\"#777777\">no finite values</text>\n";
    s += "<g class=\"series-group\">\n";
    for (std::size_t i = 0; i < spec.series.size(); ++i)
        series(s, f, spec.series[i], i);
    s += "</g>\n";
    legend(s, spec, legend_top, f.left);
    s += "</svg>\n";
    return s;
}

} // namespace kestrel
