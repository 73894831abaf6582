#include "analysis/image.h"

namespace gelnet {

const std::vector<OptionDescriptor<ImageOptions>>& ImageOptionTable() {
  using O = ImageOptions;
  static const auto* const kTable = new std::vector<OptionDescriptor<O>>{
      Option<O>(
          "subtract_plane", [](auto& o) -> auto& { return o.subtract_plane; },
          "images: subtract the least-squares plane of the whole image first"),
      Option<O>(
          "row_level_order",
          [](auto& o) -> auto& { return o.row_level_order; }, Bounds{-1.0, true, 9.0, true, 0},
          "images: subtract from every row its least-squares polynomial of "
          "this order (0 the mean, 1 a line; -1 none)"),
  };
  return *kTable;
}

bool ImageOptions::IsValid(std::string* error) const {
  return ValidateOptions(*this, ImageOptionTable(), {}, error);
}

}  // namespace gelnet
