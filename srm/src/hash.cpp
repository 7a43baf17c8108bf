// XXH64 (xxHash, 64-bit), after the published specification (Yann Collet, BSD-2-Clause reference xxhash.c).
#include <throwkit/srm/hash.hpp>

#include <algorithm>

namespace throwkit::srm
{
namespace
{

constexpr std::uint64_t P1 = 0x9E3779B185EBCA87ULL;
constexpr std::uint64_t P2 = 0xC2B2AE3D27D4EB4FULL;
constexpr std::uint64_t P3 = 0x165667B19E3779F9ULL;
constexpr std::uint64_t P4 = 0x85EBCA77C2B2AE63ULL;
constexpr std::uint64_t P5 = 0x27D4EB2F165667C5ULL;

inline std::uint64_t rotl(std::uint64_t x, int r)
{
    return (x << r) | (x >> (64 - r));
}

inline std::uint64_t read64(const unsigned char* p)
{
    std::uint64_t v;
    std::memcpy(&v, p, 8);  // little-endian host (x86-64, AArch64): the file format is little-endian too
    return v;
}

inline std::uint32_t read32(const unsigned char* p)
{
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

inline std::uint64_t round(std::uint64_t acc, std::uint64_t input)
{
    acc += input * P2;
    acc = rotl(acc, 31);
    return acc * P1;
}

inline std::uint64_t mergeRound(std::uint64_t acc, std::uint64_t val)
{
    acc ^= round(0, val);
    return acc * P1 + P4;
}

inline void stripes(std::uint64_t v[4], const unsigned char*& p, const unsigned char* limit)
{
    std::uint64_t v1 = v[0], v2 = v[1], v3 = v[2], v4 = v[3];
    while (p + 32 <= limit)
    {
        v1 = round(v1, read64(p));
        v2 = round(v2, read64(p + 8));
        v3 = round(v3, read64(p + 16));
        v4 = round(v4, read64(p + 24));
        p += 32;
    }
    v[0] = v1;
    v[1] = v2;
    v[2] = v3;
    v[3] = v4;
}

std::uint64_t finish(std::uint64_t h, const unsigned char* p, std::size_t len)
{
    while (len >= 8)
    {
        h ^= round(0, read64(p));
        h = rotl(h, 27) * P1 + P4;
        p += 8;
        len -= 8;
    }
    if (len >= 4)
    {
        h ^= static_cast<std::uint64_t>(read32(p)) * P1;
        h = rotl(h, 23) * P2 + P3;
        p += 4;
        len -= 4;
    }
    while (len > 0)
    {
        h ^= static_cast<std::uint64_t>(*p) * P5;
        h = rotl(h, 11) * P1;
        ++p;
        --len;
    }
    h ^= h >> 33;
    h *= P2;
    h ^= h >> 29;
    h *= P3;
    h ^= h >> 32;
    return h;
}

std::uint64_t converge(const std::uint64_t v[4])
{
    std::uint64_t h = rotl(v[0], 1) + rotl(v[1], 7) + rotl(v[2], 12) + rotl(v[3], 18);
    for (int k = 0; k < 4; ++k)
        h = mergeRound(h, v[k]);
    return h;
}

}  // namespace

std::uint64_t xxh64(const void* data, std::size_t size, std::uint64_t seed)
{
    const auto* p = static_cast<const unsigned char*>(data);
    const unsigned char* end = p + size;
    std::uint64_t h;
    if (size >= 32)
    {
        std::uint64_t v[4] = {seed + P1 + P2, seed + P2, seed, seed - P1};
        stripes(v, p, end);
        h = converge(v);
    }
    else
        h = seed + P5;
    h += static_cast<std::uint64_t>(size);
    return finish(h, p, static_cast<std::size_t>(end - p));
}

Xxh64Stream::Xxh64Stream(std::uint64_t seed) : v_{seed + P1 + P2, seed + P2, seed, seed - P1}, seed_(seed) {}

void Xxh64Stream::update(const void* data, std::size_t size)
{
    const auto* p = static_cast<const unsigned char*>(data);
    const unsigned char* end = p + size;
    total_ += size;
    if (bufSize_ > 0)
    {
        const std::size_t take = std::min<std::size_t>(32 - bufSize_, size);
        std::memcpy(buf_ + bufSize_, p, take);
        bufSize_ += take;
        p += take;
        if (bufSize_ < 32)
            return;
        const unsigned char* b = buf_;
        stripes(v_, b, buf_ + 32);
        bufSize_ = 0;
    }
    stripes(v_, p, end);
    if (p < end)
    {
        std::memcpy(buf_, p, static_cast<std::size_t>(end - p));
        bufSize_ = static_cast<std::size_t>(end - p);
    }
}

std::uint64_t Xxh64Stream::digest() const
{
    std::uint64_t h = total_ >= 32 ? converge(v_) : seed_ + P5;
    h += total_;
    return finish(h, buf_, bufSize_);
}

}  // namespace throwkit::srm
