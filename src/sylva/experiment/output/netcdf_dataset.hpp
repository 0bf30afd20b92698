#pragma once
// A netCDF-4 classic-model file written whole or not at all: under a temporary name, renamed onto its
// target by save() (core/atomic_file.hpp). Variables are defined with their values, which are put once
// every definition is made (the classic model's define mode comes first). brf.nc and lut.nc are written
// through it (docs/formats.md).

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <sylva/core/atomic_file.hpp>

namespace sylva {

using TextAttributes = std::vector<std::pair<std::string, std::string>>;

class NetcdfDataset {
 public:
  // IoError naming the target and the system's reason when it cannot be created.
  explicit NetcdfDataset(std::filesystem::path target);
  ~NetcdfDataset();
  NetcdfDataset(const NetcdfDataset&) = delete;
  NetcdfDataset& operator=(const NetcdfDataset&) = delete;

  int dimension(const std::string& name, std::size_t length);
  // Doubles over `dims`, row-major.
  void variable(const std::string& name, const std::vector<int>& dims, std::vector<double> values,
                const TextAttributes& attributes);
  // Names along `dim`, as characters over (dim, NAME_strlen) that readers decode to strings (_Encoding).
  void labels(const std::string& name, int dim, const std::vector<std::string>& names, TextAttributes attributes);
  void attribute(const std::string& name, const std::string& value);
  void attribute(const std::string& name, double value);
  // Ends the definitions, puts every variable's values, closes the file and renames it onto the target.
  void save();

 private:
  struct Values {
    std::string name;
    int var = -1;
    std::vector<double> numbers;
    std::string chars;  // of a char variable, else empty
  };

  int define(const std::string& name, int type, const std::vector<int>& dims, const TextAttributes& attributes);
  void text_attribute(int var, const std::string& name, const std::string& value);
  void check(int status, const std::string& what) const;

  AtomicPath m_file;
  int m_id = -1;
  std::vector<Values> m_values;
};

}  // namespace sylva
