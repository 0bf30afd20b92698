#pragma once
// A netCDF file read back through netCDF's C API, independently of sylva's writers (brf.nc, lut.nc).

#include <netcdf.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace sylva::test {

// A netCDF file opened for reading through the C API, independently of the writer.
class NcFile {
 public:
  explicit NcFile(const std::filesystem::path& path) { ok(nc_open(path.c_str(), NC_NOWRITE, &m_id), path.string()); }
  ~NcFile() { nc_close(m_id); }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;

  int format() const {
    int f = 0;
    ok(nc_inq_format(m_id, &f), "format");
    return f;
  }
  std::size_t dimension(const std::string& name) const {
    int dim = -1;
    std::size_t n = 0;
    ok(nc_inq_dimid(m_id, name.c_str(), &dim), name);
    ok(nc_inq_dimlen(m_id, dim, &n), name);
    return n;
  }
  bool has_variable(const std::string& name) const {
    int var = -1;
    return nc_inq_varid(m_id, name.c_str(), &var) == NC_NOERR;
  }
  // The names of the variable's dimensions, in order.
  std::vector<std::string> dimensions_of(const std::string& name) const {
    const int var = id(name);
    int n = 0;
    ok(nc_inq_varndims(m_id, var, &n), name);
    std::vector<int> dims(std::size_t(n), 0);
    ok(nc_inq_vardimid(m_id, var, dims.data()), name);
    std::vector<std::string> out;
    for (int d : dims) {
      char s[NC_MAX_NAME + 1] = {};
      ok(nc_inq_dimname(m_id, d, s), name);
      out.emplace_back(s);
    }
    return out;
  }
  std::vector<double> doubles(const std::string& name) const {
    std::size_t n = 1;
    for (const std::string& d : dimensions_of(name)) n *= dimension(d);
    std::vector<double> v(n);
    ok(nc_get_var_double(m_id, id(name), v.data()), name);
    return v;
  }
  // A char variable over (n, length) as n strings, trailing NULs dropped.
  std::vector<std::string> strings(const std::string& name) const {
    const std::vector<std::string> dims = dimensions_of(name);
    const std::size_t n = dimension(dims.at(0)), width = dimension(dims.at(1));
    std::string chars(n * width, '\0');
    ok(nc_get_var_text(m_id, id(name), chars.data()), name);
    std::vector<std::string> out;
    for (std::size_t i = 0; i < n; ++i)
      out.push_back(std::string(chars.c_str() + i * width, strnlen(chars.c_str() + i * width, width)));
    return out;
  }
  // A text attribute of a variable ("" for the file's own).
  std::string text(const std::string& var, const std::string& name) const {
    const int v = var.empty() ? NC_GLOBAL : id(var);
    std::size_t n = 0;
    ok(nc_inq_attlen(m_id, v, name.c_str(), &n), var + ":" + name);
    std::string s(n, '\0');
    ok(nc_get_att_text(m_id, v, name.c_str(), s.data()), var + ":" + name);
    return s;
  }
  double number(const std::string& name) const {
    double x = 0;
    ok(nc_get_att_double(m_id, NC_GLOBAL, name.c_str(), &x), name);
    return x;
  }

 private:
  int id(const std::string& name) const {
    int var = -1;
    ok(nc_inq_varid(m_id, name.c_str(), &var), name);
    return var;
  }
  static void ok(int status, const std::string& what) {
    if (status != NC_NOERR) throw std::runtime_error(what + ": " + nc_strerror(status));
  }
  int m_id = -1;
};

}  // namespace sylva::test
