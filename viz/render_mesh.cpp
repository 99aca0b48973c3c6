#include "viz/render_mesh.hpp"

#include <assimp/cimport.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>

#include "src/common/input_file.hpp"
#include "src/common/error.hpp"

namespace boresight::viz {
namespace {

using SimTK::Vec3;
using SimTK::Vec4;

MeshVertex vertex(const Vec3& p, const Vec3& n, const Vec4& c) {
    MeshVertex v;
    for (int i = 0; i < 3; ++i) {
        v.p[i] = static_cast<float>(p[i]);
        v.n[i] = static_cast<float>(n[i]);
    }
    for (int i = 0; i < 4; ++i) v.c[i] = static_cast<float>(c[i]);
    return v;
}

std::uint32_t push(TriMesh& m, const MeshVertex& v) {
    m.vertices.push_back(v);
    return static_cast<std::uint32_t>(m.vertices.size() - 1);
}

void quad(TriMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}

Vec3 toVec3(const float* f) { return Vec3(f[0], f[1], f[2]); }

}  // namespace

void TriMesh::append(const TriMesh& other, const SimTK::Transform& X) {
    const auto base = static_cast<std::uint32_t>(vertices.size());
    vertices.reserve(vertices.size() + other.vertices.size());
    for (const MeshVertex& v : other.vertices) {
        MeshVertex w = v;
        const Vec3 p = X * toVec3(v.p);
        const Vec3 n = X.R() * toVec3(v.n);
        for (int i = 0; i < 3; ++i) {
            w.p[i] = static_cast<float>(p[i]);
            w.n[i] = static_cast<float>(n[i]);
        }
        vertices.push_back(w);
    }
    indices.reserve(indices.size() + other.indices.size());
    for (std::uint32_t i : other.indices) indices.push_back(base + i);
}

TriMesh makeBox(const Vec3& size, const Vec4& rgba) {
    TriMesh m;
    const Vec3 h = size / 2;
    for (int axis = 0; axis < 3; ++axis) {
        for (int sign : {-1, 1}) {
            Vec3 n(0);
            n[axis] = sign;
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            Vec3 du(0), dv(0);
            du[u] = h[u];
            dv[v] = h[v];
            Vec3 c(0);
            c[axis] = sign * h[axis];
            // Counter-clockwise seen from outside: (du x dv) points along +axis.
            if (sign < 0) std::swap(du, dv);
            std::uint32_t a = push(m, vertex(c - du - dv, n, rgba));
            std::uint32_t b = push(m, vertex(c + du - dv, n, rgba));
            std::uint32_t cc = push(m, vertex(c + du + dv, n, rgba));
            std::uint32_t d = push(m, vertex(c - du + dv, n, rgba));
            quad(m, a, b, cc, d);
        }
    }
    return m;
}

TriMesh makeCylinder(double r, double length, const Vec4& rgba, int sides) {
    TriMesh m;
    const double h = length / 2;
    std::vector<std::uint32_t> bottom, top;
    for (int i = 0; i <= sides; ++i) {
        const double a = 2 * SimTK::Pi * i / sides;
        const Vec3 n(std::cos(a), std::sin(a), 0);
        bottom.push_back(push(m, vertex(Vec3(r * n[0], r * n[1], -h), n, rgba)));
        top.push_back(push(m, vertex(Vec3(r * n[0], r * n[1], h), n, rgba)));
    }
    for (int i = 0; i < sides; ++i) quad(m, bottom[i], bottom[i + 1], top[i + 1], top[i]);
    for (int cap : {-1, 1}) {
        const Vec3 n(0, 0, cap);
        std::uint32_t centre = push(m, vertex(Vec3(0, 0, cap * h), n, rgba));
        std::vector<std::uint32_t> ring;
        for (int i = 0; i <= sides; ++i) {
            const double a = 2 * SimTK::Pi * i / sides;
            ring.push_back(push(m, vertex(Vec3(r * std::cos(a), r * std::sin(a), cap * h), n, rgba)));
        }
        for (int i = 0; i < sides; ++i) {
            if (cap > 0) m.indices.insert(m.indices.end(), {centre, ring[i], ring[i + 1]});
            else m.indices.insert(m.indices.end(), {centre, ring[i + 1], ring[i]});
        }
    }
    return m;
}

TriMesh makeSphere(double r, const Vec4& rgba, int slices, int stacks) {
    TriMesh m;
    for (int j = 0; j <= stacks; ++j) {
        const double theta = SimTK::Pi * j / stacks;  // from +z
        for (int i = 0; i <= slices; ++i) {
            const double phi = 2 * SimTK::Pi * i / slices;
            const Vec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
            push(m, vertex(r * n, n, rgba));
        }
    }
    const int row = slices + 1;
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            const std::uint32_t a = j * row + i, b = a + 1, c = a + row, d = c + 1;
            m.indices.insert(m.indices.end(), {a, c, d, a, d, b});
        }
    return m;
}

TriMesh loadMeshFile(const std::string& path, const Vec3& scale, const Vec4& rgba, bool forceColor) {
    const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                           aiProcess_PreTransformVertices | aiProcess_SortByPType;
    checkInputFile(path, kMaxInputFileBytes, "mesh");  // a regular file of bounded size, before assimp opens it
    const aiScene* scene = aiImportFile(path.c_str(), flags);
    if (!scene) throw InputError(path, "", std::string("cannot load mesh: ") + aiGetErrorString());
    TriMesh out;
    const bool flip = scale[0] * scale[1] * scale[2] < 0;  // mirrored: keep outward winding
    for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
        const aiMesh* mesh = scene->mMeshes[mi];
        if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        Vec4 colour = rgba;
        if (!forceColor && mesh->mMaterialIndex < scene->mNumMaterials) {
            const aiMaterial* mat = scene->mMaterials[mesh->mMaterialIndex];
            aiString name;
            const bool isDefault = mat->Get(AI_MATKEY_NAME, name) == AI_SUCCESS &&
                                   std::string(name.C_Str()) == AI_DEFAULT_MATERIAL_NAME;
            aiColor4D d;
            if (!isDefault && aiGetMaterialColor(mat, AI_MATKEY_COLOR_DIFFUSE, &d) == AI_SUCCESS) {
                float opacity = 1;
                if (aiGetMaterialFloat(mat, AI_MATKEY_OPACITY, &opacity) != AI_SUCCESS) opacity = 1;
                colour = Vec4(d.r, d.g, d.b, std::min(d.a, opacity));
            }
        }
        const auto base = static_cast<std::uint32_t>(out.vertices.size());
        for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
            const aiVector3D& p = mesh->mVertices[v];
            Vec3 n(0, 0, 1);
            if (mesh->mNormals) {
                const aiVector3D& q = mesh->mNormals[v];
                // Normals transform with the inverse transpose of the scale.
                n = Vec3(q.x / scale[0], q.y / scale[1], q.z / scale[2]);
                const double len = n.norm();
                n = len > 0 ? n / len : Vec3(0, 0, 1);
            }
            out.vertices.push_back(vertex(Vec3(p.x * scale[0], p.y * scale[1], p.z * scale[2]), n, colour));
        }
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices != 3) continue;
            if (flip) out.indices.insert(out.indices.end(), {base + face.mIndices[0], base + face.mIndices[2], base + face.mIndices[1]});
            else out.indices.insert(out.indices.end(), {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
        }
    }
    aiReleaseImport(scene);
    if (out.empty()) throw InputError(path, "", "mesh file has no triangles");
    return out;
}

TriMesh makeTube(const std::vector<SimTK::Transform>& frames, double radius, const Vec4& rgba, int sub, int sides) {
    TriMesh m;
    if (frames.size() < 2 || radius <= 0) return m;
    // Sample the axis: positions, tangents and a reference "y" direction.
    std::vector<Vec3> P, T, Y;
    for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
        const Vec3 p0 = frames[i].p(), p1 = frames[i + 1].p();
        const double chord = (p1 - p0).norm();
        const Vec3 t0 = Vec3(frames[i].R().x()) * chord, t1 = Vec3(frames[i + 1].R().x()) * chord;
        const Vec3 y0 = Vec3(frames[i].R().y()), y1 = Vec3(frames[i + 1].R().y());
        for (int k = (i == 0 ? 0 : 1); k <= sub; ++k) {
            const double s = double(k) / sub, s2 = s * s, s3 = s2 * s;
            const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
            const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
            P.push_back(h00 * p0 + h10 * t0 + h01 * p1 + h11 * t1);
            Vec3 t = d00 * p0 + d10 * t0 + d01 * p1 + d11 * t1;
            T.push_back(t.norm() > 0 ? t / t.norm() : Vec3(frames[i].R().x()));
            Y.push_back((1 - s) * y0 + s * y1);
        }
    }
    const int rings = static_cast<int>(P.size());
    std::vector<std::vector<std::uint32_t>> ring(rings);
    std::vector<Vec3> U(rings), V(rings);
    for (int r = 0; r < rings; ++r) {
        Vec3 u = Y[r] - dot(Y[r], T[r]) * T[r];
        if (u.norm() < 1e-9) u = Vec3(SimTK::UnitVec3(T[r]).perp());
        u = u / u.norm();
        U[r] = u;
        V[r] = cross(T[r], u);
        for (int k = 0; k <= sides; ++k) {
            const double a = 2 * SimTK::Pi * k / sides;
            const Vec3 n = std::cos(a) * U[r] + std::sin(a) * V[r];
            ring[r].push_back(push(m, vertex(P[r] + radius * n, n, rgba)));
        }
    }
    for (int r = 0; r + 1 < rings; ++r)
        for (int k = 0; k < sides; ++k) quad(m, ring[r][k], ring[r + 1][k], ring[r + 1][k + 1], ring[r][k + 1]);
    for (int end : {0, rings - 1}) {
        const Vec3 n = end == 0 ? Vec3(-T[end]) : T[end];
        std::uint32_t centre = push(m, vertex(P[end], n, rgba));
        std::vector<std::uint32_t> cap;
        for (int k = 0; k <= sides; ++k) {
            const double a = 2 * SimTK::Pi * k / sides;
            cap.push_back(push(m, vertex(P[end] + radius * (std::cos(a) * U[end] + std::sin(a) * V[end]), n, rgba)));
        }
        for (int k = 0; k < sides; ++k) {
            if (end == 0) m.indices.insert(m.indices.end(), {centre, cap[k + 1], cap[k]});
            else m.indices.insert(m.indices.end(), {centre, cap[k], cap[k + 1]});
        }
    }
    return m;
}

void extendBounds(const TriMesh& mesh, const SimTK::Transform& X, Vec3& lo, Vec3& hi) {
    for (const MeshVertex& v : mesh.vertices) {
        const Vec3 p = X * toVec3(v.p);
        for (int i = 0; i < 3; ++i) {
            lo[i] = std::min(lo[i], p[i]);
            hi[i] = std::max(hi[i], p[i]);
        }
    }
}

}  // namespace boresight::viz
