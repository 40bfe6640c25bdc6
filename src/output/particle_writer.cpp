#include "output/particle_writer.hpp"

#include <hdf5.h>

#include <cstdio>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "output/atomic_file.hpp"
#include "shoal/physics/eos.hpp"

namespace shoal {

namespace {

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5 error: " + what);
}

void write_dataset(hid_t file, const char* name, hid_t type, const void* data, hsize_t n, hsize_t cols) {
  const hsize_t dims[2] = {n, cols};
  const hid_t space = H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr);
  const hid_t set = H5Dcreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) {
    H5Sclose(space);
    throw std::runtime_error(std::string("HDF5: cannot create dataset ") + name);
  }
  const herr_t written = n > 0 ? H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : 0;
  const herr_t closed = H5Dclose(set);  // closing flushes: a full disk may fail here too
  H5Sclose(space);
  check(written < 0 ? written : closed, std::string("write ") + name);
}

void write_attribute(hid_t file, const char* name, hid_t type, const void* value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(attr, type, value), name);
  H5Aclose(attr);
  H5Sclose(space);
}

template <class T>
std::vector<T> read_dataset(hid_t file, const char* name, hid_t type, std::size_t cols) {
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  if (set < 0) throw std::runtime_error(std::string("HDF5: no dataset ") + name);
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  std::vector<T> v(dims[0] * cols);
  if (dims[0] > 0) check(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), name);
  H5Sclose(space);
  H5Dclose(set);
  return v;
}

// Once per process, before the first HDF5 call: Shoal reports HDF5's failures in its own words (HDF5's error
// stack would fill stderr), and the library does not close files at exit. Every file Shoal opens is closed where
// it is used; a file whose close failed (a full disk) would otherwise be closed again by HDF5 1.10's exit
// handler, which crashes on it.
void prepare_hdf5() {
  static const bool once = [] {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)once;
}

std::string step_name(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "step_%04d.h5", index);
  return buf;
}

}  // namespace

ParticleWriter::ParticleWriter(std::string run_dir) : dir_(std::move(run_dir)) {
  prepare_hdf5();
  make_directories(dir_ + "/particles");
}

void ParticleWriter::write(const Particles& p, const Constants& c, double time, long step) {
  const std::string rel = "particles/" + step_name(int(frames_.size()));
  const std::string path = dir_ + "/" + rel;
  const std::string tmp = path + ".tmp";
  const hsize_t n = p.size();
  std::vector<real> pressure(n);
  const TaitEos eos(c.rho0, c.gamma, c.c0, c.background_pressure);
  for (std::size_t i = 0; i < n; ++i) pressure[i] = eos.pressure(p.rho[i]);
  std::vector<std::uint32_t> connectivity(n);
  std::iota(connectivity.begin(), connectivity.end(), 0u);

  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) fail_output(tmp, "cannot create " + tmp);
  const bool surface = p.surface_type.size() == n && p.surface_normal.size() == n;
  try {
    write_attribute(file, "time", H5T_NATIVE_DOUBLE, &time);
    write_attribute(file, "step", H5T_NATIVE_LONG, &step);
    write_dataset(file, "position", H5T_NATIVE_DOUBLE, p.pos.data(), n, 3);
    write_dataset(file, "velocity", H5T_NATIVE_FLOAT, p.vel.data(), n, 3);
    write_dataset(file, "density", H5T_NATIVE_FLOAT, p.rho.data(), n, 1);
    write_dataset(file, "pressure", H5T_NATIVE_FLOAT, pressure.data(), n, 1);
    write_dataset(file, "type", H5T_NATIVE_UINT8, p.type.data(), n, 1);
    write_dataset(file, "id", H5T_NATIVE_UINT32, p.id.data(), n, 1);
    write_dataset(file, "connectivity", H5T_NATIVE_UINT32, connectivity.data(), n, 1);
    if (surface) {
      write_dataset(file, "surface_type", H5T_NATIVE_UINT8, p.surface_type.data(), n, 1);
      write_dataset(file, "surface_normal", H5T_NATIVE_FLOAT, p.surface_normal.data(), n, 3);
    }
  } catch (const std::runtime_error& e) {
    H5Fclose(file);
    fail_output(tmp, std::string(e.what()) + " in " + tmp + " (disk full or file-size limit?)");
  }
  if (H5Fclose(file) < 0) fail_output(tmp, "cannot finish " + tmp + " (disk full or file-size limit?)");
  commit_file(tmp, path);
  frames_.push_back({rel, time, std::size_t(n), surface});
  write_xdmf();
}

void ParticleWriter::resume(const std::vector<FrameRecord>& frames) {
  frames_ = frames;
  write_xdmf();  // frames written after the checkpoint (a run killed between the two) drop out of the index
}

void ParticleWriter::write_xdmf() const {
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& f : frames_) {
    const auto item = [&](const char* dims, const char* type, int prec, const char* set) {
      std::ostringstream s;
      s << "<DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\"" << prec
        << "\" Format=\"HDF\">" << f.file << ":/" << set << "</DataItem>";
      return s.str();
    };
    const std::string n = std::to_string(f.n), n3 = n + " 3";
    x << "   <Grid Name=\"" << f.file << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << f.time << "\"/>\n"
      << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">"
      << item(n.c_str(), "UInt", 4, "connectivity") << "</Topology>\n"
      << "    <Geometry GeometryType=\"XYZ\">" << item(n3.c_str(), "Float", 8, "position") << "</Geometry>\n"
      << "    <Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">" << item(n.c_str(), "UInt", 4, "id")
      << "</Attribute>\n"
      << "    <Attribute Name=\"type\" AttributeType=\"Scalar\" Center=\"Node\">"
      << item(n.c_str(), "UChar", 1, "type") << "</Attribute>\n"
      << "    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">"
      << item(n3.c_str(), "Float", 4, "velocity") << "</Attribute>\n"
      << "    <Attribute Name=\"density\" AttributeType=\"Scalar\" Center=\"Node\">"
      << item(n.c_str(), "Float", 4, "density") << "</Attribute>\n"
      << "    <Attribute Name=\"pressure\" AttributeType=\"Scalar\" Center=\"Node\">"
      << item(n.c_str(), "Float", 4, "pressure") << "</Attribute>\n";
    if (f.surface)
      x << "    <Attribute Name=\"surface_type\" AttributeType=\"Scalar\" Center=\"Node\">"
        << item(n.c_str(), "UChar", 1, "surface_type") << "</Attribute>\n"
        << "    <Attribute Name=\"surface_normal\" AttributeType=\"Vector\" Center=\"Node\">"
        << item(n3.c_str(), "Float", 4, "surface_normal") << "</Attribute>\n";
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  write_file_atomic(dir_ + "/particles.xdmf", x.str());
}

ParticleFrame read_particle_frame(const std::string& path) {
  prepare_hdf5();
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("cannot open " + path);
  ParticleFrame f;
  const hid_t t = H5Aopen(file, "time", H5P_DEFAULT);
  H5Aread(t, H5T_NATIVE_DOUBLE, &f.time);
  H5Aclose(t);
  const hid_t s = H5Aopen(file, "step", H5P_DEFAULT);
  H5Aread(s, H5T_NATIVE_LONG, &f.step);
  H5Aclose(s);
  const auto pos = read_dataset<double>(file, "position", H5T_NATIVE_DOUBLE, 3);
  const auto vel = read_dataset<float>(file, "velocity", H5T_NATIVE_FLOAT, 3);
  f.particles.rho = read_dataset<real>(file, "density", H5T_NATIVE_FLOAT, 1);
  f.pressure = read_dataset<real>(file, "pressure", H5T_NATIVE_FLOAT, 1);
  f.particles.type = read_dataset<std::uint8_t>(file, "type", H5T_NATIVE_UINT8, 1);
  f.particles.id = read_dataset<std::uint32_t>(file, "id", H5T_NATIVE_UINT32, 1);
  std::vector<float> normal;
  if (H5Lexists(file, "surface_type", H5P_DEFAULT) > 0) {
    f.particles.surface_type = read_dataset<std::uint8_t>(file, "surface_type", H5T_NATIVE_UINT8, 1);
    normal = read_dataset<float>(file, "surface_normal", H5T_NATIVE_FLOAT, 3);
  }
  H5Fclose(file);
  const std::size_t n = f.particles.id.size();
  f.particles.pos.resize(n);
  f.particles.vel.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    f.particles.pos[i] = Vec3d(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
    f.particles.vel[i] = Vec3f(vel[3 * i], vel[3 * i + 1], vel[3 * i + 2]);
  }
  for (std::size_t i = 0; i + 2 < normal.size(); i += 3) f.particles.surface_normal.emplace_back(normal[i], normal[i + 1], normal[i + 2]);
  return f;
}

}  // namespace shoal
