// Paths and the trail: polylines in R^N uploaded as points and segment records (renderer.hpp,
// set_paths, set_trail).
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/detail/gl_util.hpp>
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/renderer.hpp>

#include <fmt/format.h>

#include <cstdint>

namespace sw::render {

void Renderer::Impl::upload_lines(detail::LineSet& ls, const std::vector<Polyline>& lines,
                                  const Vec& center) {
  ls.N = lines.empty() ? (mesh ? N : 3) : lines.front().dimension;
  for (auto& l : lines)
    if (l.dimension != ls.N)
      throw ArgumentError(fmt::format("paths of mixed dimension ({} and {})", ls.N, l.dimension));
  const bool cpu = detail::blocks_for(ls.N) > detail::kMaxGpuBlocks;
  ls.blocks = cpu ? 1 : detail::blocks_for(ls.N);
  ls.ambient.clear();
  std::vector<float> col;
  std::vector<std::int32_t> segs;
  std::int32_t base = 0;
  for (auto& l : lines) {
    const size_t n = l.size();
    if (n < 2) continue;
    ls.ambient.insert(ls.ambient.end(), l.points.begin(), l.points.begin() + n * ls.N);
    for (size_t i = 0; i < n; ++i) {
      col.insert(col.end(), l.color.begin(), l.color.end());
      if (i + 1 < n)
        segs.insert(segs.end(), {base + std::int32_t(i), base + std::int32_t(i + 1), 0, 0});
    }
    base += std::int32_t(n);
  }
  ls.npts = size_t(base);
  const Vec c = center.size() == ls.N ? center : Vec::Zero(ls.N);
  if (cpu)  // filled by the CPU fallback each frame
    ls.points.upload(std::vector<float>(ls.npts * 4, 0.0f));
  else
    ls.points.upload(detail::pack_blocks(ls.ambient.data(), ls.npts, ls.N, ls.blocks, c));
  ls.colors.upload(col);
  ls.segs.upload(segs);
  ls.count = GLsizei(segs.size() / 4);
}

void Renderer::set_paths(const std::vector<Polyline>& paths) {
  impl_->path_lines = paths;
  const size_t n = paths.size();
  if (n > kDistinctPathColors)
    for (size_t i = 0; i < n; ++i) impl_->path_lines[i].color = path_index_color(i, n);
  impl_->upload_lines(impl_->paths, impl_->path_lines, center_);
}

void Renderer::set_trail(const Polyline& trail) {
  impl_->upload_lines(impl_->trail, {trail}, center_);
}

}  // namespace sw::render
