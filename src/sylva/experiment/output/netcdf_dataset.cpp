#include <sylva/experiment/output/netcdf_dataset.hpp>

#include <netcdf.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include <sylva/core/error.hpp>

namespace sylva {

NetcdfDataset::NetcdfDataset(std::filesystem::path target) : m_file(std::move(target)) {
  // netCDF-4 reports any failure to create a file as "Permission denied": the system's reason first.
  if (!std::ofstream(m_file.temp()))
    throw IoError(fmt::format("cannot write '{}': {}", m_file.target().string(), std::strerror(errno)));
  check(nc_create(m_file.temp().c_str(), NC_CLOBBER | NC_NETCDF4 | NC_CLASSIC_MODEL, &m_id), "creating it");
}

NetcdfDataset::~NetcdfDataset() {
  if (m_id >= 0) nc_abort(m_id);  // before m_file removes the temporary
}

int NetcdfDataset::dimension(const std::string& name, std::size_t length) {
  int id = -1;
  check(nc_def_dim(m_id, name.c_str(), length, &id), fmt::format("defining dimension '{}' ({})", name, length));
  return id;
}

void NetcdfDataset::variable(const std::string& name, const std::vector<int>& dims, std::vector<double> values,
                             const TextAttributes& attributes) {
  const int var = define(name, NC_DOUBLE, dims, attributes);
  m_values.push_back({name, var, std::move(values), {}});
}

void NetcdfDataset::labels(const std::string& name, int dim, const std::vector<std::string>& names,
                           TextAttributes attributes) {
  std::size_t width = 1;
  for (const std::string& s : names) width = std::max(width, s.size());
  std::string chars(names.size() * width, '\0');
  for (std::size_t i = 0; i < names.size(); ++i)
    std::copy(names[i].begin(), names[i].end(), chars.begin() + std::ptrdiff_t(i * width));
  attributes.emplace_back("_Encoding", "utf-8");
  const int var = define(name, NC_CHAR, {dim, dimension(name + "_strlen", width)}, attributes);
  m_values.push_back({name, var, {}, std::move(chars)});
}

void NetcdfDataset::attribute(const std::string& name, const std::string& value) { text_attribute(NC_GLOBAL, name, value); }

void NetcdfDataset::attribute(const std::string& name, double value) {
  check(nc_put_att_double(m_id, NC_GLOBAL, name.c_str(), NC_DOUBLE, 1, &value), fmt::format("writing attribute '{}'", name));
}

void NetcdfDataset::save() {
  check(nc_enddef(m_id), "ending its definitions");
  for (const Values& v : m_values)
    check(v.chars.empty() ? nc_put_var_double(m_id, v.var, v.numbers.data()) : nc_put_var_text(m_id, v.var, v.chars.data()),
          fmt::format("writing variable '{}'", v.name));
  const int status = nc_close(m_id);
  m_id = -1;
  check(status, "closing it");
  m_file.commit();
}

int NetcdfDataset::define(const std::string& name, int type, const std::vector<int>& dims, const TextAttributes& attributes) {
  int var = -1;
  check(nc_def_var(m_id, name.c_str(), nc_type(type), int(dims.size()), dims.data(), &var),
        fmt::format("defining variable '{}'", name));
  for (const auto& [key, value] : attributes) text_attribute(var, key, value);
  return var;
}

void NetcdfDataset::text_attribute(int var, const std::string& name, const std::string& value) {
  check(nc_put_att_text(m_id, var, name.c_str(), value.size(), value.data()), fmt::format("writing attribute '{}'", name));
}

void NetcdfDataset::check(int status, const std::string& what) const {
  if (status != NC_NOERR)
    throw IoError(fmt::format("cannot write '{}': {}: {}", m_file.target().string(), what, nc_strerror(status)));
}

}  // namespace sylva
