#include "src/model/superelement_hdf5.hpp"

#include <H5Cpp.h>

#include <filesystem>

#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/input_file.hpp"

namespace boresight::model {

namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr const char* kFormat = "boresight-superelement";
constexpr int kVersion = 1;

std::string readStringAttr(const H5::H5Object& obj, const char* name) {
    H5::Attribute a = obj.openAttribute(name);
    H5::StrType st = a.getStrType();
    std::string v;
    a.read(st, v);
    return v;
}

void writeStringAttr(H5::H5Object& obj, const char* name, const std::string& value) {
    H5::StrType st(H5::PredType::C_S1, value.size() + 1);
    H5::Attribute a = obj.createAttribute(name, st, H5::DataSpace(H5S_SCALAR));
    a.write(st, value.c_str());
}

/// True if every component of an absolute path exists (H5Lexists fails on a
/// missing intermediate group).
bool exists(H5::H5File& f, const std::string& path) {
    std::size_t pos = 0;
    while ((pos = path.find('/', pos + 1)) != std::string::npos)
        if (!f.nameExists(path.substr(0, pos))) return false;
    return f.nameExists(path);
}

RowMatrix readMatrix(H5::H5File& f, const std::string& name, const std::string& path, const std::string& where,
                     int expectRank) {
    if (!exists(f, name)) throw InputError(path, where, "missing dataset " + name);
    H5::DataSet ds = f.openDataSet(name);
    H5::DataSpace sp = ds.getSpace();
    const int rank = sp.getSimpleExtentNdims();
    if (rank != expectRank)
        throw InputError(path, where, "dataset " + name + " has rank " + std::to_string(rank) + ", expected " +
                                          std::to_string(expectRank));
    hsize_t dims[2] = {1, 1};
    sp.getSimpleExtentDims(dims);
    // A dataset's extent is a header field: bound it before allocating (a
    // superelement has at most a few thousand degrees of freedom).
    constexpr hsize_t kMaxDim = 100000, kMaxValues = hsize_t(1) << 27;  // 1 GiB of doubles
    if (dims[0] > kMaxDim || dims[1] > kMaxDim || dims[0] * dims[1] > kMaxValues)
        throw InputError(path, where, "dataset " + name + " is " + std::to_string(dims[0]) + " x " +
                                          std::to_string(dims[1]) + ", larger than a superelement can be");
    RowMatrix m(static_cast<Eigen::Index>(dims[0]), expectRank == 2 ? static_cast<Eigen::Index>(dims[1]) : 1);
    if (m.size() > 0) ds.read(m.data(), H5::PredType::NATIVE_DOUBLE);
    return m;
}

void writeMatrix(H5::Group& g, const char* name, const RowMatrix& m, int rank, const char* unit) {
    hsize_t dims[2] = {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())};
    H5::DataSet ds = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(rank, dims));
    if (m.size() > 0) ds.write(m.data(), H5::PredType::NATIVE_DOUBLE);
    if (unit) writeStringAttr(ds, "unit", unit);
}

}  // namespace

ReducedSuperelement readSuperelementHdf5(const std::string& path, const std::string& where) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path, where, "superelement data file not found");
    checkInputFile(path, kMaxInputFileBytes, where.empty() ? "superelement data file" : where + ": superelement data file");
    ReducedSuperelement r;
    r.source = path;
    try {
        H5::Exception::dontPrint();
        H5::H5File f(path, H5F_ACC_RDONLY);
        H5::Group root = f.openGroup("/");
        if (!root.attrExists("format") || readStringAttr(root, "format") != kFormat)
            throw InputError(path, where, std::string("not a superelement file (root attribute format != '") + kFormat + "')");
        for (const auto& [attr, unit] : {std::pair<const char*, const char*>{"length_unit", "m"}, {"mass_unit", "kg"},
                                         {"time_unit", "s"}, {"angle_unit", "rad"}}) {
            if (!root.attrExists(attr)) throw InputError(path, where, std::string("missing root attribute ") + attr);
            const std::string u = readStringAttr(root, attr);
            if (u != unit)
                throw InputError(path, where, std::string(attr) + " is '" + u + "'; only SI ('" + unit +
                                                  "') is accepted: convert the data first");
        }
        r.M = readMatrix(f, "/M", path, where, 2);
        r.K = readMatrix(f, "/K", path, where, 2);
        const RowMatrix p = readMatrix(f, "/interface/position", path, where, 1);
        if (p.rows() != 3) throw InputError(path, where, "/interface/position must have 3 entries");
        r.p_SF = SimTK::Vec3(p(0), p(1), p(2));
        if (exists(f, "/modes/damping_ratio")) r.dampingRatio = readMatrix(f, "/modes/damping_ratio", path, where, 1).col(0);
        if (exists(f, "/outputs")) {
            const RowMatrix pos = readMatrix(f, "/outputs/position", path, where, 2);
            r.outputT = readMatrix(f, "/outputs/transformation", path, where, 2);
            if (!exists(f, "/outputs/names")) throw InputError(path, where, "missing dataset /outputs/names");
            H5::DataSet ds = f.openDataSet("/outputs/names");
            hsize_t n = 0;
            ds.getSpace().getSimpleExtentDims(&n);
            H5::StrType st = ds.getStrType();
            if (st.isVariableStr()) {
                std::vector<char*> buf(n, nullptr);
                ds.read(buf.data(), st);
                for (char* c : buf) r.outputNames.push_back(c ? c : "");
                H5::DataSet::vlenReclaim(buf.data(), st, ds.getSpace());
            } else {
                const std::size_t len = st.getSize();
                std::vector<char> buf(n * len);
                ds.read(buf.data(), st);
                for (hsize_t i = 0; i < n; ++i) {
                    std::string s(&buf[i * len], len);
                    r.outputNames.push_back(s.substr(0, s.find('\0')));
                }
            }
            if (pos.cols() != 3 || pos.rows() != static_cast<Eigen::Index>(n))
                throw InputError(path, where, "size mismatch: /outputs/position must be (points x 3) with one row per name");
            for (Eigen::Index i = 0; i < pos.rows(); ++i) r.outputPositions.emplace_back(pos(i, 0), pos(i, 1), pos(i, 2));
        }
    } catch (const H5::Exception& e) {
        throw InputError(path, where, "cannot read superelement HDF5: " + e.getDetailMsg());
    }
    return r;
}

void writeSuperelementHdf5(const std::string& path, const ReducedSuperelement& r) {
    AtomicFile out(path);
    try {
        H5::Exception::dontPrint();
        H5::H5File f(out.tempPath().string(), H5F_ACC_TRUNC);
        H5::Group root = f.openGroup("/");
        writeStringAttr(root, "format", kFormat);
        H5::Attribute v = root.createAttribute("version", H5::PredType::NATIVE_INT, H5::DataSpace(H5S_SCALAR));
        v.write(H5::PredType::NATIVE_INT, &kVersion);
        writeStringAttr(root, "length_unit", "m");
        writeStringAttr(root, "mass_unit", "kg");
        writeStringAttr(root, "time_unit", "s");
        writeStringAttr(root, "angle_unit", "rad");
        writeMatrix(root, "M", r.M, 2, "kg, kg m, kg m^2 by DOF pair; x = [u_F (tx ty tz rx ry rz); eta]");
        writeMatrix(root, "K", r.K, 2, "N/m, N/rad, N m/rad by DOF pair");
        H5::Group itf = f.createGroup("/interface");
        RowMatrix p(3, 1);
        p << r.p_SF[0], r.p_SF[1], r.p_SF[2];
        writeMatrix(itf, "position", p, 1, "m");
        if (r.dampingRatio.size()) {
            H5::Group modes = f.createGroup("/modes");
            writeMatrix(modes, "damping_ratio", RowMatrix(r.dampingRatio), 1, "1");
        }
        if (!r.outputNames.empty()) {
            H5::Group g = f.createGroup("/outputs");
            RowMatrix pos(static_cast<Eigen::Index>(r.outputPositions.size()), 3);
            for (std::size_t i = 0; i < r.outputPositions.size(); ++i)
                for (int k = 0; k < 3; ++k) pos(static_cast<Eigen::Index>(i), k) = r.outputPositions[i][k];
            writeMatrix(g, "position", pos, 2, "m");
            writeMatrix(g, "transformation", r.outputT, 2, "m, rad per unit x");
            H5::StrType st(H5::PredType::C_S1, H5T_VARIABLE);
            hsize_t n = r.outputNames.size();
            H5::DataSet ds = g.createDataSet("names", st, H5::DataSpace(1, &n));
            std::vector<const char*> c;
            for (const auto& s : r.outputNames) c.push_back(s.c_str());
            ds.write(c.data(), st);
        }
        f.close();
    } catch (const H5::Exception& e) {
        throw RunError(path + ": cannot write superelement HDF5: " + e.getDetailMsg());
    }
    out.commit();
}

}  // namespace boresight::model
