#pragma once
/// \file output.hpp
/// Where the text outputs go (`trace`, `family`, `haptic`, `walk` state): a file written
/// atomically (sw::write_file_atomic) or standard output, in pieces, so a large output is
/// never held whole.
#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <string_view>

namespace sw::io {

/// Where text output goes, a piece at a time.
using TextPut = std::function<void(std::string_view)>;

/// Write what `produce` puts to `path` ("" or "-" = standard output) through
/// sw::write_file_atomic: refuses to overwrite an existing file unless `force`; if `produce`
/// or a write throws, the temporary file is removed and `path` is left as it was.
/// \param path     destination file, or "" / "-" for standard output
/// \param force    replace an existing file
/// \param produce  called once with the sink; may throw
/// \throw FileExistsError when the file exists (without force); IoError when writing fails;
///        whatever `produce` throws
void write_output(const std::string& path, bool force,
                  const std::function<void(const TextPut&)>& produce);

/// write_output() of `j` as `j.dump(2)` and a newline, serialised in pieces (not first into
/// one string: a family's JSON can be 150 MB).
/// \throw as write_output()
/// \param path   destination file, or "" / "-" for standard output
/// \param j      the JSON value
/// \param force  replace an existing file
void write_json_output(const std::string& path, const nlohmann::json& j, bool force);

}  // namespace sw::io
