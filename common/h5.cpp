// HDF5 helpers: typed datasets and attributes with IoErrors that name file and object.
#include "common/h5.hpp"

#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::common::h5 {

std::string where(const H5::H5Object& o) {
  try {
    return cat(o.getFileName(), ":", o.getObjName());
  } catch (const H5::Exception&) {
    return "<hdf5 object>";
  }
}

namespace {
template <class T>
void write_any(H5::Group& g, const std::string& name, const std::vector<T>& v,
               std::vector<hsize_t> dims, const H5::PredType& type) {
  if (dims.empty()) dims = {hsize_t(v.size())};
  hsize_t n = 1;
  for (auto d : dims) n *= d;
  if (n != v.size()) throw InternalError(cat("h5: dataset ", name, " shape does not match its size"));
  try {
    H5::DataSpace space(int(dims.size()), dims.data());
    H5::DataSet ds = g.createDataSet(name, type, space);
    if (!v.empty()) ds.write(v.data(), type);
  } catch (const H5::Exception& e) {
    throw IoError(cat(where(g), "/", name, ": cannot write dataset: ", e.getDetailMsg()));
  }
}

template <class T>
std::vector<T> read_any(const H5::Group& g, const std::string& name, std::vector<hsize_t>* dims,
                        const H5::PredType& type) {
  if (!g.nameExists(name)) throw IoError(cat(where(g), ": missing dataset \"", name, "\""));
  try {
    H5::DataSet ds = g.openDataSet(name);
    H5::DataSpace space = ds.getSpace();
    std::vector<hsize_t> d(space.getSimpleExtentNdims());
    space.getSimpleExtentDims(d.data());
    hsize_t n = 1;
    for (auto x : d) n = x != 0 && n > (hsize_t(1) << 40) / x ? hsize_t(-1) : n * x;
    // A corrupt header can declare far more elements than the file holds: check before allocating.
    const hsize_t stored = ds.getStorageSize();
    const bool chunked_or_compact = ds.getCreatePlist().getLayout() != H5D_CONTIGUOUS;
    if (n == hsize_t(-1) || (!chunked_or_compact && stored < n * sizeof(T)))
      throw IoError(cat(where(g), "/", name, ": dataset declares ", n == hsize_t(-1) ? std::string("an impossible number of")
                                                                                    : std::to_string(n),
                        " values but the file stores ", stored, " bytes (corrupt or truncated file)"));
    std::vector<T> v(n);
    if (n) ds.read(v.data(), type);
    if (dims) *dims = d;
    return v;
  } catch (const H5::Exception& e) {
    throw IoError(cat(where(g), "/", name, ": cannot read dataset: ", e.getDetailMsg()));
  }
}
}  // namespace

void write_doubles(H5::Group& g, const std::string& name, const std::vector<double>& v,
                   const std::vector<hsize_t>& dims) {
  write_any(g, name, v, dims, H5::PredType::NATIVE_DOUBLE);
}
void write_ints(H5::Group& g, const std::string& name, const std::vector<long long>& v,
                const std::vector<hsize_t>& dims) {
  write_any(g, name, v, dims, H5::PredType::NATIVE_LLONG);
}
std::vector<double> read_doubles(const H5::Group& g, const std::string& name, std::vector<hsize_t>* dims) {
  return read_any<double>(g, name, dims, H5::PredType::NATIVE_DOUBLE);
}
std::vector<long long> read_ints(const H5::Group& g, const std::string& name, std::vector<hsize_t>* dims) {
  return read_any<long long>(g, name, dims, H5::PredType::NATIVE_LLONG);
}

void set_attr(H5::H5Object& o, const std::string& name, const std::string& value) {
  try {
    H5::StrType t(H5::PredType::C_S1, value.empty() ? 1 : value.size());
    H5::Attribute a = o.createAttribute(name, t, H5::DataSpace(H5S_SCALAR));
    a.write(t, value.empty() ? std::string(1, '\0') : value);
  } catch (const H5::Exception& e) {
    throw IoError(cat(where(o), ": cannot write attribute ", name, ": ", e.getDetailMsg()));
  }
}
void set_attr(H5::H5Object& o, const std::string& name, double value) {
  try {
    o.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR))
        .write(H5::PredType::NATIVE_DOUBLE, &value);
  } catch (const H5::Exception& e) {
    throw IoError(cat(where(o), ": cannot write attribute ", name, ": ", e.getDetailMsg()));
  }
}
void set_attr(H5::H5Object& o, const std::string& name, long long value) {
  try {
    o.createAttribute(name, H5::PredType::NATIVE_LLONG, H5::DataSpace(H5S_SCALAR))
        .write(H5::PredType::NATIVE_LLONG, &value);
  } catch (const H5::Exception& e) {
    throw IoError(cat(where(o), ": cannot write attribute ", name, ": ", e.getDetailMsg()));
  }
}
bool has_attr(const H5::H5Object& o, const std::string& name) { return o.attrExists(name); }

namespace {
H5::Attribute open_attr(const H5::H5Object& o, const std::string& name) {
  if (!o.attrExists(name)) throw IoError(cat(where(o), ": missing attribute \"", name, "\""));
  return o.openAttribute(name);
}
}  // namespace

std::string attr_string(const H5::H5Object& o, const std::string& name) {
  H5::Attribute a = open_attr(o, name);
  if (a.getTypeClass() != H5T_STRING)
    throw IoError(cat(where(o), ": attribute \"", name, "\" should be a string"));
  std::string s;
  a.read(a.getStrType(), s);
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}
double attr_double(const H5::H5Object& o, const std::string& name) {
  H5::Attribute a = open_attr(o, name);
  if (a.getTypeClass() != H5T_FLOAT && a.getTypeClass() != H5T_INTEGER)
    throw IoError(cat(where(o), ": attribute \"", name, "\" should be a number"));
  double v = 0;
  a.read(H5::PredType::NATIVE_DOUBLE, &v);
  return v;
}
long long attr_int(const H5::H5Object& o, const std::string& name) {
  H5::Attribute a = open_attr(o, name);
  if (a.getTypeClass() != H5T_INTEGER)
    throw IoError(cat(where(o), ": attribute \"", name, "\" should be an integer"));
  long long v = 0;
  a.read(H5::PredType::NATIVE_LLONG, &v);
  return v;
}

H5::H5File open_read(const std::string& path) {
  H5::Exception::dontPrint();
  try {
    return H5::H5File(path, H5F_ACC_RDONLY);
  } catch (const H5::Exception& e) {
    throw IoError(cat(path, ": cannot open as HDF5 (missing, unreadable or not an HDF5 file)"));
  }
}

}  // namespace jetgroove::common::h5
