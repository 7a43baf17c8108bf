// throwkit::srm -- the counter-based random numbers and the hashes the sparse reachable maps are built on.
//
// Everything here is a pure function of its arguments, so a map depends only on its inputs, never on how the
// work was split over threads or machines.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace throwkit::srm
{

/// High 64 bits of the 128-bit product a * b.
inline std::uint64_t mulHigh64(std::uint64_t a, std::uint64_t b)
{
    __extension__ typedef unsigned __int128 U128;
    return static_cast<std::uint64_t>((static_cast<U128>(a) * b) >> 64);
}

/// SplitMix64's output function (Steele, Lea, Flood, OOPSLA 2014): a bijective 64-bit mixer.
inline std::uint64_t mix64(std::uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

/// The golden-ratio increment of SplitMix64.
constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;

/// A double uniform in [0, 1) from the top 53 bits of a 64-bit word.
inline double unitDouble(std::uint64_t bits)
{
    return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

/// The random stream of one sample: word j of sample i of a build seeded with `seed` is
/// `mix64(streamSeed(seed, i) + (j + 1) * kGolden)`, i.e. SplitMix64 started at streamSeed(seed, i).
/// Sample i's joints therefore depend on (seed, i) only ("counter-based"), whatever thread draws them.
inline std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t index)
{
    return mix64(seed ^ 0x5EED5EED5EED5EEDULL) ^ (index * 0xD1B54A32D192ED03ULL);
}

/// A small counter-based generator (SplitMix64). Copyable; `draw(k)` gives word k without advancing.
class CounterRng
{
public:
    /// \param seed any 64-bit value; \param stream independent sub-stream (e.g. a trial or sample index)
    explicit CounterRng(std::uint64_t seed = 0, std::uint64_t stream = 0) : base_(streamSeed(seed, stream)) {}
    /// The next 64 random bits.
    std::uint64_t next() { return mix64(base_ + (++counter_) * kGolden); }
    /// Word k of the stream (k >= 0), independent of the generator's position.
    std::uint64_t draw(std::uint64_t k) const { return mix64(base_ + (k + 1) * kGolden); }
    /// Uniform double in [0, 1).
    double uniform() { return unitDouble(next()); }
    /// Uniform integer in [0, n) (n > 0), by Lemire's multiply-shift (bias < n / 2^64).
    std::uint64_t below(std::uint64_t n)
    {
        return mulHigh64(next(), n);
    }
    std::uint64_t counter() const { return counter_; }

private:
    std::uint64_t base_ = 0;
    std::uint64_t counter_ = 0;
};

/// XXH64 (Yann Collet's xxHash, 64-bit variant) of `size` bytes; the SRM file checksum and the cache key.
/// Streams at several GB/s, so verifying a large map on load stays within milliseconds.
std::uint64_t xxh64(const void* data, std::size_t size, std::uint64_t seed = 0);

/// Incremental XXH64 (same result as xxh64() over the concatenated input).
class Xxh64Stream
{
public:
    explicit Xxh64Stream(std::uint64_t seed = 0);
    void update(const void* data, std::size_t size);
    std::uint64_t digest() const;

private:
    std::uint64_t v_[4];
    std::uint64_t seed_;
    std::uint64_t total_ = 0;
    unsigned char buf_[32];
    std::size_t bufSize_ = 0;
};

/// 16 lowercase hex digits of a 64-bit value.
inline void toHex16(std::uint64_t v, char out[17])
{
    static const char digits[] = "0123456789abcdef";
    for (int k = 15; k >= 0; --k)
    {
        out[k] = digits[v & 15];
        v >>= 4;
    }
    out[16] = '\0';
}

}  // namespace throwkit::srm
