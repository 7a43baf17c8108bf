// Building FCL shapes and pre-test volumes from URDF collision elements; meshes through assimp.
#include "internal.hpp"

#include <throwkit/robots/errors.hpp>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace throwkit::collision
{
namespace
{

struct MeshData
{
    std::vector<Eigen::Vector3d> vertices;
    std::vector<fcl::Triangle> triangles;
};

void collectNode(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, MeshData& out)
{
    const aiMatrix4x4 T = parent * node->mTransformation;
    for (unsigned m = 0; m < node->mNumMeshes; ++m)
    {
        const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
        const size_t base = out.vertices.size();
        for (unsigned v = 0; v < mesh->mNumVertices; ++v)
        {
            const aiVector3D p = T * mesh->mVertices[v];
            out.vertices.emplace_back(p.x, p.y, p.z);
        }
        for (unsigned f = 0; f < mesh->mNumFaces; ++f)
        {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices != 3)
                continue;  // points and lines carry no volume
            out.triangles.emplace_back(base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]);
        }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
        collectNode(scene, node->mChildren[c], T, out);
}

/// Read every triangle of a mesh file (node transforms applied, COLLADA up-axis ignored as ROS tools do).
MeshData loadMesh(const std::string& file, const std::string& what)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw InputError(what + ": mesh file '" + file + "' does not exist");
    if (!std::ifstream(file).good())
        throw InputError(what + ": mesh file '" + file + "' is not readable");
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const aiScene* scene = importer.ReadFile(
        file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
    if (!scene || !scene->mRootNode)
        throw InputError(what + ": cannot read mesh '" + file + "': " + importer.GetErrorString());
    MeshData out;
    collectNode(scene, scene->mRootNode, aiMatrix4x4(), out);
    if (out.triangles.empty())
        throw InputError(what + ": mesh '" + file + "' has no triangles");
    return out;
}

}  // namespace

Shape makeShape(const robots::Model& model, int link, int element, const CheckerOptions& options)
{
    const auto& g = model.links[static_cast<size_t>(link)].collisions[static_cast<size_t>(element)];
    const std::string what = "link '" + model.links[static_cast<size_t>(link)].name + "' collision element " +
                             std::to_string(element);
    const double s = options.scale, p = options.padding;
    Shape sh;
    sh.link = link;
    sh.element = element;
    sh.local = g.origin;
    using Kind = Shape::Kind;
    switch (g.shape)
    {
        case robots::CollisionGeometry::Shape::Box: {
            sh.kind = Kind::Box;
            sh.rawHalf = 0.5 * g.size;
            sh.half = 0.5 * (g.size * s) + Eigen::Vector3d::Constant(p);
            sh.geom = std::make_shared<fcl::Boxd>(2.0 * sh.half);
            sh.obbHalf = sh.half;
            sh.sphereRadius = sh.half.norm();
            break;
        }
        case robots::CollisionGeometry::Shape::Cylinder: {
            sh.kind = Kind::Cylinder;
            sh.rawRadius = g.radius;
            sh.rawHalfLength = 0.5 * g.length;
            sh.radius = g.radius * s + p;
            sh.halfLength = 0.5 * g.length * s + p;
            sh.geom = std::make_shared<fcl::Cylinderd>(sh.radius, 2.0 * sh.halfLength);
            sh.obbHalf = Eigen::Vector3d(sh.radius, sh.radius, sh.halfLength);
            sh.sphereRadius = std::hypot(sh.radius, sh.halfLength);
            sh.capsule = true;
            sh.capsuleHalf = sh.halfLength;
            sh.capsuleRadius = sh.radius;
            break;
        }
        case robots::CollisionGeometry::Shape::Sphere: {
            sh.kind = Kind::Sphere;
            sh.rawRadius = g.radius;
            sh.radius = g.radius * s + p;
            sh.geom = std::make_shared<fcl::Sphered>(sh.radius);
            sh.obbHalf = Eigen::Vector3d::Constant(sh.radius);
            sh.sphereRadius = sh.radius;
            sh.capsule = true;
            sh.capsuleHalf = 0.0;
            sh.capsuleRadius = sh.radius;
            break;
        }
        case robots::CollisionGeometry::Shape::Mesh: {
            sh.kind = Kind::Mesh;
            if (g.meshFile.empty())
                throw InputError(what + ": mesh '" + g.meshUri +
                                 "' not found (searched the model's folder and its parents, --package-path and "
                                 "ROS_PACKAGE_PATH)");
            MeshData mesh = loadMesh(g.meshFile, what + " ('" + g.meshUri + "')");
            for (auto& v : mesh.vertices)
                v = v.cwiseProduct(g.meshScale);
            sh.rawVertices = mesh.vertices;
            Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
            for (const auto& v : mesh.vertices)
            {
                lo = lo.cwiseMin(v);
                hi = hi.cwiseMax(v);
            }
            const Eigen::Vector3d c = 0.5 * (lo + hi);
            std::vector<Eigen::Vector3d> verts = mesh.vertices;
            if (s != 1.0)
                for (auto& v : verts)
                    v = c + s * (v - c);
            if (p != 0.0)
            {
                // Offset along area-weighted vertex normals (outward for consistently wound meshes).
                std::vector<Eigen::Vector3d> normal(verts.size(), Eigen::Vector3d::Zero());
                for (const auto& t : mesh.triangles)
                {
                    const Eigen::Vector3d n = (verts[t[1]] - verts[t[0]]).cross(verts[t[2]] - verts[t[0]]);
                    for (int k = 0; k < 3; ++k)
                        normal[t[k]] += n;
                }
                for (size_t i = 0; i < verts.size(); ++i)
                {
                    const double len = normal[i].norm();
                    if (len > 0)
                        verts[i] += p * normal[i] / len;
                }
            }
            auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
            bvh->beginModel(static_cast<int>(mesh.triangles.size()), static_cast<int>(verts.size()));
            bvh->addSubModel(verts, mesh.triangles);
            bvh->endModel();
            bvh->computeLocalAABB();
            sh.geom = bvh;
            lo = Eigen::Vector3d::Constant(INFINITY);
            hi = -lo;
            for (const auto& v : verts)
            {
                lo = lo.cwiseMin(v);
                hi = hi.cwiseMax(v);
            }
            sh.obbCenter = 0.5 * (lo + hi);
            sh.obbHalf = 0.5 * (hi - lo);
            double r = 0.0;
            for (const auto& v : verts)
                r = std::max(r, (v - sh.obbCenter).norm());
            sh.sphereRadius = r;
            sh.vertices = std::move(verts);
            break;
        }
    }
    if (sh.kind != Kind::Mesh)
        sh.geom->computeLocalAABB();
    switch (sh.kind)
    {
        case Kind::Sphere:
            sh.hasInner = true;
            sh.innerRadius = sh.radius;
            break;
        case Kind::Cylinder:
            sh.hasInner = true;
            if (sh.halfLength >= sh.radius)
            {
                sh.innerAxis = 2;
                sh.innerRadius = sh.radius;
                sh.innerHalf = sh.halfLength - sh.radius;
            }
            else
            {
                sh.innerAxis = 0;  // a disc: a capsule along a diameter
                sh.innerRadius = sh.halfLength;
                sh.innerHalf = sh.radius - sh.halfLength;
            }
            break;
        case Kind::Box: {
            sh.hasInner = true;
            int k = 0;
            sh.half.maxCoeff(&k);
            const double r = std::min(sh.half[(k + 1) % 3], sh.half[(k + 2) % 3]);
            sh.innerAxis = k;
            sh.innerRadius = r;
            sh.innerHalf = sh.half[k] - r;
            break;
        }
        case Kind::Mesh: break;
    }
    sh.obbHalf += Eigen::Vector3d::Constant(kCullSlack);
    sh.sphereRadius += kCullSlack;
    sh.capsuleRadius += sh.capsule ? kCullSlack : 0.0;
    sh.sphereCenter = sh.local.act(sh.obbCenter);
    // Snap an axis-aligned origin rotation (rpy multiples of pi/2 give entries like 6e-17) to an exact signed
    // permutation; the shape's orientation changes by < 1e-12 rad and the queries skip a 3x3 product.
    sh.permuted = true;
    for (int j = 0; j < 3 && sh.permuted; ++j)
    {
        int found = -1;
        for (int i = 0; i < 3; ++i)
        {
            const double v = sh.local.rotation(i, j);
            if (std::fabs(std::fabs(v) - 1.0) < 1e-12)
            {
                found = i;
                sh.sign[j] = v > 0 ? 1.0 : -1.0;
            }
            else if (std::fabs(v) > 1e-12)
                found = -2;
        }
        if (found < 0)
            sh.permuted = false;
        else
            sh.perm[j] = static_cast<std::int8_t>(found);
    }
    if (sh.permuted)
        for (int j = 0; j < 3; ++j)
        {
            sh.local.rotation.col(j).setZero();
            sh.local.rotation(sh.perm[j], j) = sh.sign[j];
        }
    return sh;
}

double lowestZ(const Shape& s, const Eigen::Matrix3d& R, const Eigen::Vector3d& t, bool raw)
{
    switch (s.kind)
    {
        case Shape::Kind::Box: {
            const Eigen::Vector3d& h = raw ? s.rawHalf : s.half;
            return t.z() - std::fabs(R(2, 0)) * h.x() - std::fabs(R(2, 1)) * h.y() - std::fabs(R(2, 2)) * h.z();
        }
        case Shape::Kind::Sphere:
            return t.z() - (raw ? s.rawRadius : s.radius);
        case Shape::Kind::Cylinder: {
            const double az = R(2, 2);
            const double r = raw ? s.rawRadius : s.radius, hl = raw ? s.rawHalfLength : s.halfLength;
            return t.z() - hl * std::fabs(az) - r * std::sqrt(std::max(0.0, 1.0 - az * az));
        }
        case Shape::Kind::Mesh: {
            const auto& verts = raw ? s.rawVertices : s.vertices;
            const double r0 = R(2, 0), r1 = R(2, 1), r2 = R(2, 2);
            double lo = INFINITY;
            for (const auto& v : verts)
                lo = std::min(lo, r0 * v.x() + r1 * v.y() + r2 * v.z());
            return lo + t.z();
        }
    }
    return t.z();
}

Eigen::Vector3d lowestPoint(const Shape& s, const Eigen::Matrix3d& R, const Eigen::Vector3d& t, bool raw)
{
    switch (s.kind)
    {
        case Shape::Kind::Box: {
            const Eigen::Vector3d& h = raw ? s.rawHalf : s.half;
            Eigen::Vector3d p = t;
            for (int i = 0; i < 3; ++i)
                p -= (R(2, i) >= 0 ? 1.0 : -1.0) * h[i] * R.col(i);
            return p;
        }
        case Shape::Kind::Sphere:
            return t - Eigen::Vector3d(0, 0, raw ? s.rawRadius : s.radius);
        case Shape::Kind::Cylinder: {
            const double r = raw ? s.rawRadius : s.radius, hl = raw ? s.rawHalfLength : s.halfLength;
            const Eigen::Vector3d a = R.col(2);
            Eigen::Vector3d p = t - (a.z() >= 0 ? 1.0 : -1.0) * hl * a;
            Eigen::Vector3d d = -Eigen::Vector3d::UnitZ() + a.z() * a;  // -z without its axial part
            const double n = d.norm();
            if (n > 1e-12)
                p += r * d / n;
            return p;
        }
        case Shape::Kind::Mesh: {
            const auto& verts = raw ? s.rawVertices : s.vertices;
            double lo = INFINITY;
            Eigen::Vector3d best = Eigen::Vector3d::Zero();
            for (const auto& v : verts)
            {
                const double z = R.row(2).dot(v);
                if (z < lo)
                {
                    lo = z;
                    best = v;
                }
            }
            return R * best + t;
        }
    }
    return t;
}

}  // namespace throwkit::collision
