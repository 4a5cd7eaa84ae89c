#include "AccessorReader.h"

#include <algorithm>
#include <cstring>
#include <span>

namespace nacre::scene::gltf {
namespace {

// A loader limit, not a glTF one: no accessor may ask for more than 2^28 values (1 GiB of floats),
// whatever its count says, so that a hostile count cannot exhaust memory.
constexpr std::uint64_t kMaxValues = std::uint64_t{1} << 28;

std::uint64_t componentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0; // INT (5124), DOUBLE and anything else are not glTF 2.0 component types
    }
}

template <typename T> T load(const std::uint8_t* bytes) {
    T value;
    std::memcpy(&value, bytes, sizeof(T)); // accessors need not be aligned for us; memcpy is exact
    return value;
}

std::uint32_t componentToIndex(const std::uint8_t* bytes, int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return bytes[0];
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return load<std::uint16_t>(bytes);
    default:
        return load<std::uint32_t>(bytes);
    }
}

// The bytes [offset, offset + length) of a buffer view, range-checked against its buffer.
std::span<const std::uint8_t> viewBytes(const tinygltf::Model& model, int viewIndex,
                                        const LoadContext& context, const std::string& where) {
    if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= model.bufferViews.size())
        context.fail("bufferView index " + std::to_string(viewIndex) + " out of range (" +
                         std::to_string(model.bufferViews.size()) + " buffer views)",
                     where);
    const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(viewIndex)];
    const std::string viewPlace = at("bufferViews", static_cast<std::size_t>(viewIndex));
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
        context.fail("buffer index " + std::to_string(view.buffer) + " out of range", viewPlace + ".buffer");
    const auto& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
    const std::uint64_t offset = view.byteOffset;
    const std::uint64_t length = view.byteLength;
    if (offset > data.size() || length > data.size() - offset)
        context.fail("buffer view lies outside its buffer of " + std::to_string(data.size()) + " bytes",
                     viewPlace);
    return std::span<const std::uint8_t>(data).subspan(offset, length);
}

// Checks that `count` elements of `elementSize` bytes, `stride` apart, from `offset` fit in `length`.
void checkRange(std::uint64_t offset, std::uint64_t count, std::uint64_t stride, std::uint64_t elementSize,
                std::uint64_t length, const LoadContext& context, const std::string& what,
                const std::string& where) {
    if (offset > length)
        context.fail(what + " byteOffset " + std::to_string(offset) + " lies past its buffer view of " +
                         std::to_string(length) + " bytes",
                     where);
    // offset <= length (a buffer's size), count <= 2^28 and stride <= 252 keep this far from overflowing.
    const std::uint64_t end = offset + (count - 1) * stride + elementSize;
    if (end > length)
        context.fail(what + " needs bytes [" + std::to_string(offset) + ", " + std::to_string(end) +
                         ") but its buffer view has " + std::to_string(length),
                     where);
}

} // namespace

int componentCount(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return 1;
    case TINYGLTF_TYPE_VEC2:
        return 2;
    case TINYGLTF_TYPE_VEC3:
        return 3;
    case TINYGLTF_TYPE_VEC4:
        return 4;
    case TINYGLTF_TYPE_MAT2:
        return 4;
    case TINYGLTF_TYPE_MAT3:
        return 9;
    case TINYGLTF_TYPE_MAT4:
        return 16;
    default:
        return 0;
    }
}

float componentToFloat(const std::uint8_t* bytes, int componentType, bool normalized) {
    // §3.11 (Animations, "implementations MUST use following equations"): signed max(c / 2^(b-1)-1, -1),
    // unsigned c / 2^b-1.
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const auto c = static_cast<float>(load<std::int8_t>(bytes));
        return normalized ? std::max(c / 127.0f, -1.0f) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
        const auto c = static_cast<float>(bytes[0]);
        return normalized ? c / 255.0f : c;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        const auto c = static_cast<float>(load<std::int16_t>(bytes));
        return normalized ? std::max(c / 32767.0f, -1.0f) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        const auto c = static_cast<float>(load<std::uint16_t>(bytes));
        return normalized ? c / 65535.0f : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return static_cast<float>(load<std::uint32_t>(bytes));
    default:
        return load<float>(bytes);
    }
}

const tinygltf::Accessor& AccessorReader::accessor(int accessorIndex, const std::string& usedBy) const {
    if (accessorIndex < 0 || static_cast<std::size_t>(accessorIndex) >= model_.accessors.size())
        context_.fail("accessor index " + std::to_string(accessorIndex) + " out of range (" +
                          std::to_string(model_.accessors.size()) + " accessors)",
                      usedBy);
    return model_.accessors[static_cast<std::size_t>(accessorIndex)];
}

std::size_t AccessorReader::elementCount(int accessorIndex, const std::string& usedBy) const {
    return accessor(accessorIndex, usedBy).count;
}

template <typename Out, typename Convert>
std::vector<Out> AccessorReader::read(int accessorIndex, const std::string& usedBy, Convert convert) const {
    const tinygltf::Accessor& acc = accessor(accessorIndex, usedBy);
    const std::string where =
        at("accessors", static_cast<std::size_t>(accessorIndex)) + ", used by " + usedBy;
    const std::uint64_t size = componentSize(acc.componentType);
    if (size == 0)
        context_.fail("componentType " + std::to_string(acc.componentType) +
                          " is not a glTF 2.0 component type",
                      where);
    const auto components = static_cast<std::uint64_t>(componentCount(acc.type));
    if (components == 0) context_.fail("unknown accessor type", where);
    if (acc.normalized && (acc.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                           acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        context_.fail("normalized is set on a FLOAT or UNSIGNED_INT accessor (§3.6.2.1 forbids it)", where);
    const std::uint64_t count = acc.count;
    if (count == 0) context_.fail("accessor count is 0", where);
    if (count > kMaxValues / components)
        context_.fail("accessor count " + std::to_string(count) + " too large", where);
    const std::uint64_t elementSize = size * components;
    // LoadLimits::maxAccessorBytes, before the values are allocated.
    const std::uint64_t decoded = count * components * sizeof(Out);
    if (decoded > maxDecodedBytes_ - std::min(decodedBytes_, maxDecodedBytes_))
        context_.fail("the accessors would decode to more than " + std::to_string(maxDecodedBytes_) +
                          " bytes (" + std::to_string(decodedBytes_) + " so far, this one " +
                          std::to_string(decoded) + "; nacre-shot --max-accessor-bytes N raises it)",
                      where);
    decodedBytes_ += decoded;

    // §3.6.2.3: an accessor without a bufferView is all zeros (sparse values may then override some).
    std::vector<Out> values(count * components, Out{});
    if (acc.bufferView >= 0) {
        const auto bytes = viewBytes(model_, acc.bufferView, context_, where);
        const tinygltf::BufferView& view = model_.bufferViews[static_cast<std::size_t>(acc.bufferView)];
        const std::uint64_t stride = view.byteStride != 0 ? view.byteStride : elementSize;
        if (stride < elementSize)
            context_.fail("byteStride " + std::to_string(stride) + " is smaller than the element size " +
                              std::to_string(elementSize),
                          where);
        checkRange(acc.byteOffset, count, stride, elementSize, bytes.size(), context_, "accessor", where);
        const std::uint8_t* base = bytes.data() + acc.byteOffset;
        for (std::uint64_t i = 0; i < count; ++i)
            for (std::uint64_t c = 0; c < components; ++c)
                values[i * components + c] =
                    convert(base + i * stride + c * size, acc.componentType, acc.normalized);
    }

    if (acc.sparse.isSparse) {
        const std::string sparseWhere = where + ", sparse";
        if (acc.sparse.count < 1 || static_cast<std::uint64_t>(acc.sparse.count) > count)
            context_.fail("sparse count " + std::to_string(acc.sparse.count) + " not in [1, accessor count]",
                          sparseWhere);
        const auto sparseCount = static_cast<std::uint64_t>(acc.sparse.count);
        const int indexType = acc.sparse.indices.componentType;
        if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            context_.fail("sparse indices componentType must be an unsigned integer type",
                          sparseWhere + ".indices");
        if (acc.sparse.indices.byteOffset < 0 || acc.sparse.values.byteOffset < 0)
            context_.fail("negative sparse byteOffset", sparseWhere);
        const auto indexBytes =
            viewBytes(model_, acc.sparse.indices.bufferView, context_, sparseWhere + ".indices");
        const auto valueBytes =
            viewBytes(model_, acc.sparse.values.bufferView, context_, sparseWhere + ".values");
        const std::uint64_t indexSize = componentSize(indexType);
        const auto indexOffset = static_cast<std::uint64_t>(acc.sparse.indices.byteOffset);
        const auto valueOffset = static_cast<std::uint64_t>(acc.sparse.values.byteOffset);
        // Sparse data is tightly packed (§3.6.2.3: its buffer views have no byteStride).
        checkRange(indexOffset, sparseCount, indexSize, indexSize, indexBytes.size(), context_,
                   "sparse indices", sparseWhere + ".indices");
        checkRange(valueOffset, sparseCount, elementSize, elementSize, valueBytes.size(), context_,
                   "sparse values", sparseWhere + ".values");
        for (std::uint64_t j = 0; j < sparseCount; ++j) {
            const std::uint64_t target =
                componentToIndex(indexBytes.data() + indexOffset + j * indexSize, indexType);
            if (target >= count)
                context_.fail("sparse index " + std::to_string(target) + " >= accessor count " +
                                  std::to_string(count),
                              sparseWhere + ".indices");
            const std::uint8_t* element = valueBytes.data() + valueOffset + j * elementSize;
            for (std::uint64_t c = 0; c < components; ++c)
                values[target * components + c] =
                    convert(element + c * size, acc.componentType, acc.normalized);
        }
    }
    return values;
}

std::vector<float> AccessorReader::readFloats(int accessorIndex,
                                              std::initializer_list<int> allowedComponentCounts,
                                              const std::string& usedBy, int* componentCountOut) const {
    const tinygltf::Accessor& acc = accessor(accessorIndex, usedBy);
    const int components = componentCount(acc.type);
    if (acc.type >= TINYGLTF_TYPE_MAT2 && acc.type <= TINYGLTF_TYPE_MAT4)
        context_.fail("a matrix accessor cannot be used here",
                      at("accessors", static_cast<std::size_t>(accessorIndex)) + ", used by " + usedBy);
    if (std::find(allowedComponentCounts.begin(), allowedComponentCounts.end(), components) ==
        allowedComponentCounts.end())
        context_.fail("accessor type has " + std::to_string(components) + " components, not what " + usedBy +
                          " needs",
                      at("accessors", static_cast<std::size_t>(accessorIndex)) + ", used by " + usedBy);
    if (componentCountOut) *componentCountOut = components;
    return read<float>(accessorIndex, usedBy, componentToFloat);
}

std::vector<float> AccessorReader::readMatrices4(int accessorIndex, const std::string& usedBy) const {
    const tinygltf::Accessor& acc = accessor(accessorIndex, usedBy);
    const std::string where =
        at("accessors", static_cast<std::size_t>(accessorIndex)) + ", used by " + usedBy;
    if (acc.type != TINYGLTF_TYPE_MAT4 || acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
        context_.fail("accessor must be MAT4 of FLOAT", where);
    return read<float>(accessorIndex, usedBy, componentToFloat);
}

std::vector<std::uint32_t> AccessorReader::readIndices(int accessorIndex, const std::string& usedBy) const {
    const tinygltf::Accessor& acc = accessor(accessorIndex, usedBy);
    const std::string where =
        at("accessors", static_cast<std::size_t>(accessorIndex)) + ", used by " + usedBy;
    if (acc.type != TINYGLTF_TYPE_SCALAR) context_.fail("index accessor is not SCALAR", where);
    if (acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        context_.fail("index componentType must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT", where);
    if (acc.normalized) context_.fail("index accessor is normalized", where);
    return read<std::uint32_t>(accessorIndex, usedBy, [](const std::uint8_t* bytes, int type, bool) {
        return componentToIndex(bytes, type);
    });
}

} // namespace nacre::scene::gltf
