// image_check: small assertions on images for the tests.
//   image_check finite IMAGE.pfm          every channel of every pixel is a finite number
//   image_check region SHOT REFERENCE X   SHOT's columns from X on are REFERENCE (the window's
//     [--below Y]                         scene area, right of its sidebar), and left of X
//                                         something is drawn (the sidebar); with --below, the
//                                         rows above Y are not compared (a split's labels)

#include <cmath>
#include <iostream>

#include "common/core/arguments.hpp"
#include "common/core/error.hpp"
#include "common/core/image_compare.hpp"

using namespace shadelab;

namespace {

// The part of `image` right of column `first` and below row `top`.
Image part_from(const Image& image, int first, int top) {
  Image part(image.width - first, image.height - top);
  for (int y = top; y < image.height; ++y) {
    for (int x = first; x < image.width; ++x) part.at(x - first, y - top) = image.at(x, y);
  }
  return part;
}

int check_finite(const std::string& path) {
  const Image image = read_image(path);
  long bad = 0;
  for (const glm::vec4& p : image.pixels) {
    if (!std::isfinite(p.r) || !std::isfinite(p.g) || !std::isfinite(p.b)) ++bad;
  }
  std::cout << path << ": " << bad << " pixels with NaN or Inf\n";
  return bad == 0 ? kExitSuccess : kExitFailure;
}

int check_region(const std::string& shot_path, const std::string& reference_path, int first,
                 int top) {
  const Image shot = read_image(shot_path);
  const Image reference = read_image(reference_path);
  if (shot.width != reference.width + first || shot.height != reference.height) {
    std::cout << "the screenshot is " << shot.width << "x" << shot.height << ", expected "
              << reference.width + first << "x" << reference.height << " (the render and "
              << first << " columns of sidebar)\n";
    return kExitFailure;
  }
  if (top < 0 || top >= shot.height) {
    std::cout << "--below " << top << " leaves no row of the " << shot.height << " to compare\n";
    return kExitFailure;
  }
  const CompareResult scene =
      compare_images(part_from(shot, first, top), part_from(reference, 0, top), {});
  // The sidebar must have drawn something: its columns may not all be one colour.
  long varied = 0;
  for (int y = 0; y < shot.height; ++y) {
    for (int x = 1; x < first; ++x) varied += shot.at(x, y) != shot.at(x - 1, y) ? 1 : 0;
  }
  std::cout << "scene area: " << scene.summary() << "; sidebar: " << varied
            << " pixels that differ from their left neighbour\n";
  return scene.passed({}) && varied > 1000 ? kExitSuccess : kExitFailure;
}

}  // namespace

int main(int argc, char** argv) {
  shadelab::Arguments app("Assertions on images for the tests", "image_check");
  std::string image;
  std::string reference;
  int first_column = 0;
  int top = 0;
  shadelab::Arguments& finite = app.subcommand("finite", "No NaN or Inf in a PFM image");
  finite.option("image", image).required();
  shadelab::Arguments& region =
      app.subcommand("region", "A screenshot matches a render right of a column");
  region.option("shot", image).required();
  region.option("reference", reference).required();
  region.option("first_column", first_column).required();
  region.option("--below", top, "compare only from this row down (the split's labels are above)");
  if (const auto done = app.parse(argc, argv)) return *done;
  try {
    if (finite.chosen()) return check_finite(image);
    return check_region(image, reference, first_column, top);
  } catch (const Error& error) {
    std::cerr << "image_check: " << error.what() << "\n";
    return kExitFailure;
  }
}
