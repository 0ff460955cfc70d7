#pragma once
/// \file
/// The one exception type for bad user input (maps, configs, command-line values).
/// The CLI turns it into exit code 2 and a single line `what()`.

#include <stdexcept>
#include <string>

namespace dcv {

class InputError : public std::runtime_error {
 public:
  /// \param where  file name (may be empty), \param path JSON path or field name
  /// (may be empty), \param fault what is wrong and, where possible, how to fix it.
  InputError(std::string where, std::string path, std::string fault)
      : std::runtime_error(compose(where, path, fault)),
        where_(std::move(where)), path_(std::move(path)), fault_(std::move(fault)) {}

  const std::string& where() const { return where_; }
  const std::string& path() const { return path_; }
  const std::string& fault() const { return fault_; }

 private:
  static std::string compose(const std::string& where, const std::string& path,
                             const std::string& fault) {
    std::string s;
    if (!where.empty()) s += where + ": ";
    if (!path.empty()) s += path + ": ";
    return s + fault;
  }
  std::string where_, path_, fault_;
};

}  // namespace dcv
