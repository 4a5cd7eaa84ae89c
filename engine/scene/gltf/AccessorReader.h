#pragma once
// Reads accessors (glTF 2.0 §3.6.2) into plain arrays, checking every byte range itself (64-bit
// arithmetic) instead of trusting tinygltf: offsets, byteStride, sparse indices and values.

#include "LoadContext.h"

#include <cstdint>
#include <initializer_list>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace nacre::scene::gltf {

class AccessorReader {
  public:
    // maxDecodedBytes: the bytes every read together may decode to (LoadLimits::maxAccessorBytes).
    AccessorReader(const tinygltf::Model& model, const LoadContext& context,
                   std::uint64_t maxDecodedBytes = UINT64_MAX)
        : model_(model), context_(context), maxDecodedBytes_(maxDecodedBytes) {}

    // Every component as float: count * components values. Integers are converted as values, or by
    // §3.11's normalization formulas when accessor.normalized is set. `allowedComponentCounts` lists the
    // accessor types the caller accepts (1 = SCALAR ... 4 = VEC4); `usedBy` names the referencing place.
    std::vector<float> readFloats(int accessorIndex, std::initializer_list<int> allowedComponentCounts,
                                  const std::string& usedBy, int* componentCountOut = nullptr) const;

    // A MAT4 accessor of FLOAT (inverse bind matrices, §3.7.3.1): count * 16 values, column-major.
    std::vector<float> readMatrices4(int accessorIndex, const std::string& usedBy) const;

    // An index accessor: SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT (§3.7.2.1).
    std::vector<std::uint32_t> readIndices(int accessorIndex, const std::string& usedBy) const;

    std::size_t elementCount(int accessorIndex, const std::string& usedBy) const;

    // The bytes the reads so far decoded to.
    std::uint64_t decodedBytes() const { return decodedBytes_; }

  private:
    const tinygltf::Accessor& accessor(int accessorIndex, const std::string& usedBy) const;

    template <typename Out, typename Convert>
    std::vector<Out> read(int accessorIndex, const std::string& usedBy, Convert convert) const;

    const tinygltf::Model& model_;
    const LoadContext& context_;
    std::uint64_t maxDecodedBytes_;
    mutable std::uint64_t decodedBytes_ = 0;
};

// Components of an accessor type (TINYGLTF_TYPE_SCALAR 1 ... MAT4 16; 0 for anything else).
int componentCount(int type);

// Exposed for tests: one component at `bytes` converted to float.
float componentToFloat(const std::uint8_t* bytes, int componentType, bool normalized);

} // namespace nacre::scene::gltf
