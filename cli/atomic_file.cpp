#include "atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

#include "dcv/maps/input_error.h"

namespace dcv::cli {

void write_file_atomically(const std::filesystem::path& file, std::string_view contents) {
  const std::filesystem::path dir =
      file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  // Hidden temporary beside the target: ".NAME.XXXXXX".
  std::string tmpl = (dir / ("." + file.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) {
    throw InputError(file.string(), "", std::string("cannot write: ") + std::strerror(errno));
  }
  std::FILE* f = ::fdopen(fd, "wb");
  bool ok = f != nullptr;
  if (ok) ok = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size();
  if (ok) ok = std::fflush(f) == 0 && ::fsync(fd) == 0;
  if (f) ok = (std::fclose(f) == 0) && ok;
  else ::close(fd);
  std::error_code ec;
  if (ok) {
    std::filesystem::permissions(tmpl, std::filesystem::perms(0644),
                                 std::filesystem::perm_options::replace, ec);
    std::filesystem::rename(tmpl, file, ec);
    ok = !ec;
  }
  if (!ok) {
    std::filesystem::remove(tmpl, ec);
    throw InputError(file.string(), "", "cannot write the file completely");
  }
}

}  // namespace dcv::cli
