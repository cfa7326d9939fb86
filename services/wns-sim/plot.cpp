#include "plot.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace wns::sim_cli {

using namespace wns::sim;

namespace {
std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

std::string plot_report(const MonteCarloResult& r, const std::string& png_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = fs::temp_directory_path(ec) / ("wns-sim-plot-" + std::to_string(::getpid()));
  fs::create_directories(dir, ec);
  if (ec) return "cannot create a temporary directory: " + ec.message();
  const fs::path data = dir / "steps.dat";
  {
    std::ofstream out(data);
    out << "# step visible";
    for (const FilterSummary& f : r.filters) out << ' ' << f.name << "_h " << f.name << "_psi " << f.name << "_bias";
    out << '\n';
    const std::size_t n = r.filters.front().mean_horizontal_error_m.size();
    for (std::size_t k = 0; k < n; ++k) {
      out << (k + 1) << ' ' << (k < r.visible_per_step.size() ? r.visible_per_step[k] : 0);
      for (const FilterSummary& f : r.filters) {
        out << ' ' << f.mean_horizontal_error_m[k] << ' ' << f.mean_abs_heading_error_deg[k] << ' '
            << f.example_gyro_bias_estimate_dps[k];
      }
      out << '\n';
    }
    if (!out) return "cannot write " + data.string();
  }
  const fs::path script = dir / "plot.gp";
  {
    std::ofstream g(script);
    g << "set terminal pngcairo size 1200,1400 font 'DejaVu Sans,11'\n"
      << "set output " << quote(png_path) << "\n"
      << "set multiplot layout 3,1 title " << quote("wns-sim: " + r.scenario + ", " + std::to_string(r.runs) + " runs")
      << "\n"
      << "set termoption noenhanced\nset grid\nset key outside right top\nset xlabel 'step'\n"
      << "set y2tics\nset y2range [0:13]\nset y2label 'visible satellites'\n"
      << "set logscale y\nset ylabel 'mean horizontal error (m)'\n"
      << "set title 'Horizontal position error (paper Fig. 6-8)'\n";
    g << "plot " << quote(data.string())
      << " using 1:2 axes x1y2 with steps lc rgb '#999999' dt 2 title 'visible satellites'";
    for (std::size_t i = 0; i < r.filters.size(); ++i) {
      g << ", '' using 1:" << (3 + 3 * i) << " with lines lw 2 lt " << (i + 1) << " title " << quote(r.filters[i].name);
    }
    g << "\nunset logscale y\nunset y2tics\nunset y2label\n"
      << "set ylabel 'mean |heading error| (deg)'\nset title 'Heading error'\nset yrange [0:*]\n";
    g << "plot ";
    for (std::size_t i = 0; i < r.filters.size(); ++i) {
      g << (i ? ", " : "") << quote(data.string()) << " using 1:" << (4 + 3 * i) << " with lines lw 2 lt " << (i + 1)
        << " title " << quote(r.filters[i].name);
    }
    g << "\nset yrange [*:*]\nset ylabel 'gyro bias (deg/s)'\nset title 'Gyro bias estimate against truth (run 0)'\n";
    g << "plot " << r.example_gyro_bias_true_dps << " with lines lw 3 lc rgb 'black' dt 2 title 'true bias'";
    for (std::size_t i = 0; i < r.filters.size(); ++i) {
      if (!r.filters[i].final_gyro_bias_error_dps_rms) continue;
      g << ", " << quote(data.string()) << " using 1:" << (5 + 3 * i) << " with lines lw 2 lt " << (i + 1) << " title "
        << quote(r.filters[i].name);
    }
    g << "\nunset multiplot\n";
    if (!g) return "cannot write " + script.string();
  }
  const std::string cmd = "gnuplot " + quote(script.string()) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  fs::remove_all(dir, ec);
  if (rc != 0) return "gnuplot failed (exit status " + std::to_string(rc) + "); is gnuplot installed?";
  return {};
}

}  // namespace wns::sim_cli
