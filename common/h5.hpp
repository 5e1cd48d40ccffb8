// Thin helpers over the HDF5 C++ API for 1-D/2-D double datasets and scalar attributes.
// Every failure becomes an IoError naming the file and the object.
#pragma once
#include <H5Cpp.h>

#include <string>
#include <vector>

namespace jetgroove::common::h5 {

// Datasets are row-major; dims.size() is the rank.
void write_doubles(H5::Group& g, const std::string& name, const std::vector<double>& v,
                   const std::vector<hsize_t>& dims = {});
void write_ints(H5::Group& g, const std::string& name, const std::vector<long long>& v,
                const std::vector<hsize_t>& dims = {});
// Reads a dataset of any rank; dims receives its shape.
std::vector<double> read_doubles(const H5::Group& g, const std::string& name,
                                 std::vector<hsize_t>* dims = nullptr);
std::vector<long long> read_ints(const H5::Group& g, const std::string& name,
                                 std::vector<hsize_t>* dims = nullptr);

void set_attr(H5::H5Object& o, const std::string& name, const std::string& value);
void set_attr(H5::H5Object& o, const std::string& name, double value);
void set_attr(H5::H5Object& o, const std::string& name, long long value);
bool has_attr(const H5::H5Object& o, const std::string& name);
std::string attr_string(const H5::H5Object& o, const std::string& name);
double attr_double(const H5::H5Object& o, const std::string& name);
long long attr_int(const H5::H5Object& o, const std::string& name);

// Opens a file read-only, turning HDF5's exception into IoError("<file>: not an HDF5 file ...").
H5::H5File open_read(const std::string& path);
// Location string for messages: "<file>:<object path>".
std::string where(const H5::H5Object& o);

}  // namespace jetgroove::common::h5
