// SPDX-License-Identifier: MIT
// hx fit: a shape fitted to any point cloud file.
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "core/number_text.h"
#include "io/mesh_io.h"
#include "io/point_cloud_io.h"
#include "shape/shape_fit.h"
#include "shape/shape_json.h"

namespace hx::cli {
namespace {

struct FitOptions {
  std::string cloud, shape = "superquadric", out;
  bool json = false, on_table = false;
  double outlier_ratio = 0.2;
};

int runFit(const FitOptions& options) {
  io::CloudReadReport read;
  const PointCloud cloud = io::readPointCloud(options.cloud, &read);
  const shape::ShapeKind kind = *shape::parseShapeKind(options.shape);  // CLI11 checked the name
  shape::ShapeFitOptions fit_options;
  fit_options.outlier_ratio = options.outlier_ratio;
  if (options.on_table) fit_options.support = shape::HalfSpace{Vector3::UnitZ(), 0.0};
  const shape::ShapeFit fit = shape::fitShape(cloud.positions, kind, fit_options);
  if (!options.out.empty()) io::writeMesh(fit.surface(), options.out);
  const nlohmann::ordered_json json = shape::shapeFitJson(fit);
  if (options.json) {
    std::cout << json.dump(2) << "\n";
    return 0;
  }
  std::cout << options.cloud << ": " << cloud.size() << " points"
            << (read.without_coordinates > 0 ? " (" + read.summary() + ")" : std::string()) << "\n"
            << "  " << shape::shapeKindName(kind) << ", " << fit.primitives.size() << " primitive"
            << (fit.primitives.size() == 1 ? "" : "s") << ", RMS " << fixedText(1000.0 * fit.rms_m, 3)
            << " mm, " << fit.inlierCount() << " inliers\n";
  for (const auto& primitive : json["primitives"]) {
    std::cout << "  " << primitive["kind"].get<std::string>()
              << (primitive.contains("cavity") ? " (cavity)" : "") << ": size_mm "
              << primitive["size_mm"].dump() << ", epsilon " << primitive["epsilon"].dump() << ", t_mm "
              << primitive["t_mm"].dump() << ", " << primitive["points"].get<int>() << " points\n";
  }
  if (!options.out.empty()) std::cout << "  surface written to " << options.out << "\n";
  return 0;
}

}  // namespace

std::vector<Command> addShapeCommands(CLI::App& app) {
  auto options = std::make_shared<FitOptions>();
  CLI::App* fit = app.add_subcommand(
      "fit", "Fit a plane, an upright box or superquadrics to any PLY, PCD, XYZ or CSV cloud");
  fit->add_option("CLOUD", options->cloud, "Cloud file (millimetres)")->required()->check(CLI::ExistingFile);
  fit->add_option("--shape", options->shape, "plane, box, superquadric or superquadrics (a decomposition)")
      ->capture_default_str()
      ->check(CLI::IsMember({"plane", "box", "superquadric", "superquadrics"}));
  fit->add_flag("--json", options->json, "Print JSON (shape, primitives, rms_mm, inliers, points)");
  fit->add_option("--out", options->out, "Write the fitted surface as a mesh: .ply or .iv (Open Inventor)")
      ->check([](const std::string& file) {
        const std::string extension = std::filesystem::path(file).extension().string();
        return extension == ".ply" || extension == ".iv" ? std::string()
                                                         : "expected a .ply or .iv file, got '" + file + "'";
      });
  fit->add_option("--outlier-ratio", options->outlier_ratio, "Superquadrics: the prior share of outliers")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.9));
  fit->add_flag("--on-table", options->on_table,
                "Superquadrics: the object stands on the plane z = 0 (a session's table), which its surface "
                "stays above");
  return {{fit, [options] { return runFit(*options); }}};
}

}  // namespace hx::cli
