// Small glTF files built in the test, good and deliberately bad, so that each bad-input class is
// one readable edit of a good file instead of a committed binary.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace glint::test {

inline std::string base64(const std::string& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        uint32_t v = uint32_t(uint8_t(bytes[i])) << 16 | uint32_t(uint8_t(bytes[i + 1])) << 8 | uint8_t(bytes[i + 2]);
        for (int k = 3; k >= 0; --k) out += table[(v >> (6 * k)) & 63];
    }
    if (i + 1 == bytes.size()) {
        uint32_t v = uint32_t(uint8_t(bytes[i])) << 16;
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += "==";
    } else if (i + 2 == bytes.size()) {
        uint32_t v = uint32_t(uint8_t(bytes[i])) << 16 | uint32_t(uint8_t(bytes[i + 1])) << 8;
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += table[(v >> 6) & 63];
        out += '=';
    }
    return out;
}

// Accumulates one binary buffer and the JSON that describes it.
struct GltfBuilder {
    nlohmann::json doc = {{"asset", {{"version", "2.0"}}}};
    std::string bin;

    template <class T>
    int view(const std::vector<T>& values) {
        while (bin.size() % 4) bin += '\0';
        size_t offset = bin.size();
        bin.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
        doc["bufferViews"].push_back(
            {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(T)}});
        return int(doc["bufferViews"].size() - 1);
    }
    int accessor(int view, int component_type, size_t count, const char* type) {
        doc["accessors"].push_back(
            {{"bufferView", view}, {"componentType", component_type}, {"count", count}, {"type", type}});
        return int(doc["accessors"].size() - 1);
    }
    int positions(const std::vector<float>& xyz) { return accessor(view(xyz), 5126, xyz.size() / 3, "VEC3"); }
    int indices(const std::vector<uint16_t>& i) { return accessor(view(i), 5123, i.size(), "SCALAR"); }

    // One mesh with one primitive, one node with it, one scene.
    void single_mesh(nlohmann::json primitive) {
        doc["meshes"] = {{{"primitives", {primitive}}}};
        doc["nodes"] = {{{"mesh", 0}}};
        doc["scenes"] = {{{"nodes", {0}}}};
        doc["scene"] = 0;
    }
    // The usual bad-file base: one triangle, indexed.
    void triangle() {
        int p = positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
        int i = indices({0, 1, 2});
        single_mesh({{"attributes", {{"POSITION", p}}}, {"indices", i}});
    }

    // .gltf text with the buffer as a data: URI (unless the document already names buffers).
    std::string gltf() const {
        nlohmann::json d = doc;
        if (!d.contains("buffers")) {
            d["buffers"] = {
                {{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
        }
        return d.dump(2);
    }
    // .glb bytes: JSON chunk and BIN chunk, each padded to 4 bytes.
    std::string glb() const {
        nlohmann::json d = doc;
        d["buffers"] = {{{"byteLength", bin.size()}}};
        std::string json = d.dump();
        while (json.size() % 4) json += ' ';
        std::string b = bin;
        while (b.size() % 4) b += '\0';
        auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
        return "glTF" + u32(2) + u32(uint32_t(12 + 8 + json.size() + 8 + b.size())) + u32(uint32_t(json.size())) +
               "JSON" + json + u32(uint32_t(b.size())) + std::string("BIN\0", 4) + b;
    }
};

inline void write_file(const std::filesystem::path& p, const std::string& bytes) {
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << bytes;
}

} // namespace glint::test
