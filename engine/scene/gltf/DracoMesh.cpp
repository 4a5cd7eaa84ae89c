#include "DracoMesh.h"

#include <cstring>
#include <draco/attributes/attribute_quantization_transform.h>
#include <draco/compression/decode.h>

namespace nacre::scene::gltf {

struct DracoMesh::Impl {
    std::unique_ptr<draco::Mesh> mesh;
};

namespace {

std::unique_ptr<draco::Mesh> decode(const std::uint8_t* data, std::size_t size,
                                    bool skipPositionDequantization) {
    draco::DecoderBuffer input;
    input.Init(reinterpret_cast<const char*>(data), size);
    const auto type = draco::Decoder::GetEncodedGeometryType(&input);
    if (!type.ok()) throw std::runtime_error(type.status().error_msg_string());
    if (type.value() != draco::TRIANGULAR_MESH)
        throw std::runtime_error("the data is not a triangle mesh (a point cloud?)");
    draco::Decoder decoder;
    if (skipPositionDequantization) decoder.SetSkipAttributeTransform(draco::GeometryAttribute::POSITION);
    auto decoded = decoder.DecodeMeshFromBuffer(&input);
    if (!decoded.ok()) throw std::runtime_error(decoded.status().error_msg_string());
    std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
    if (!mesh) throw std::runtime_error("no mesh");
    return mesh;
}

template <typename T>
bool convert(const draco::Mesh& mesh, const draco::PointAttribute& attribute, int components,
             std::vector<std::uint8_t>& out) {
    const std::size_t points = mesh.num_points();
    out.assign(points * static_cast<std::size_t>(components) * sizeof(T), 0);
    T value[4];
    for (std::size_t p = 0; p < points; ++p) {
        const draco::AttributeValueIndex mapped =
            attribute.mapped_index(draco::PointIndex(static_cast<std::uint32_t>(p)));
        if (mapped.value() >= attribute.size() ||
            !attribute.ConvertValue<T>(mapped, static_cast<std::int8_t>(components), value))
            return false;
        std::memcpy(out.data() + p * static_cast<std::size_t>(components) * sizeof(T), value,
                    static_cast<std::size_t>(components) * sizeof(T));
    }
    return true;
}

} // namespace

DracoMesh::DracoMesh(const std::uint8_t* data, std::size_t size) : impl_(std::make_unique<Impl>()) {
    impl_->mesh = decode(data, size, false);
}
DracoMesh::~DracoMesh() = default;
DracoMesh::DracoMesh(DracoMesh&&) noexcept = default;
DracoMesh& DracoMesh::operator=(DracoMesh&&) noexcept = default;

std::size_t DracoMesh::points() const {
    return impl_->mesh->num_points();
}
std::size_t DracoMesh::triangles() const {
    return impl_->mesh->num_faces();
}

bool DracoMesh::triangle(std::size_t t, std::uint32_t corners[3]) const {
    const draco::Mesh::Face& face = impl_->mesh->face(draco::FaceIndex(static_cast<std::uint32_t>(t)));
    for (int k = 0; k < 3; ++k) {
        corners[k] = face[static_cast<std::size_t>(k)].value();
        if (corners[k] >= impl_->mesh->num_points()) return false;
    }
    return true;
}

int DracoMesh::components(std::uint32_t uniqueId) const {
    const draco::PointAttribute* attribute = impl_->mesh->GetAttributeByUniqueId(uniqueId);
    return attribute ? attribute->num_components() : 0;
}

bool DracoMesh::values(std::uint32_t uniqueId, Component type, int components,
                       std::vector<std::uint8_t>& out) const {
    const draco::PointAttribute* attribute = impl_->mesh->GetAttributeByUniqueId(uniqueId);
    if (!attribute || components < 1 || components > 4) return false;
    const draco::Mesh& mesh = *impl_->mesh;
    switch (type) {
    case Component::Float:
        return convert<float>(mesh, *attribute, components, out);
    case Component::Int8:
        return convert<std::int8_t>(mesh, *attribute, components, out);
    case Component::Uint8:
        return convert<std::uint8_t>(mesh, *attribute, components, out);
    case Component::Int16:
        return convert<std::int16_t>(mesh, *attribute, components, out);
    case Component::Uint16:
        return convert<std::uint16_t>(mesh, *attribute, components, out);
    case Component::Uint32:
        return convert<std::uint32_t>(mesh, *attribute, components, out);
    }
    return false;
}

double DracoMesh::quantizationStep(const std::uint8_t* data, std::size_t size, std::uint32_t uniqueId) {
    const std::unique_ptr<draco::Mesh> mesh = decode(data, size, true);
    const draco::PointAttribute* attribute = mesh->GetAttributeByUniqueId(uniqueId);
    draco::AttributeQuantizationTransform quantization;
    if (!attribute || !quantization.InitFromAttribute(*attribute)) return 0.0;
    return static_cast<double>(quantization.range()) / ((1 << quantization.quantization_bits()) - 1);
}

} // namespace nacre::scene::gltf
