#include "scene/model_textures.h"

#include <algorithm>

#include "scene/input_file.h"

namespace illum {

namespace fs = std::filesystem;

ModelTextures::ModelTextures(fs::path modelFolder, const Limits& limits, std::uint64_t bytesBefore)
    : m_folder(resolvedPath(modelFolder.empty() ? fs::path(".") : modelFolder)), m_limits(limits),
      m_bytesBefore(bytesBefore) {}

std::shared_ptr<const Texture> ModelTextures::file(const std::string& name, const fs::path& folder,
                                                   const SourceLocation& where,
                                                   const std::string& what, TextureValues values) {
    std::string slashed = name;
    std::replace(slashed.begin(), slashed.end(), '\\', '/');
    // A NUL would end the name the system sees early: no such file can be meant.
    if (slashed.empty() || slashed.find('\0') != std::string::npos)
        throw InputError(where, what + ": " + excerpt(name, kQuotedPath) + " is no file name");
    const fs::path path =
        resolvedPath(fs::path(slashed).is_absolute() ? fs::path(slashed) : folder / slashed);
    const auto key = std::pair{path.string(), values};
    if (auto found = m_decoded.find(key); found != m_decoded.end())
        return found->second;
    bool allowed = isInside(path, m_folder);
    for (const std::string& other : m_limits.allowedFolders)
        allowed = allowed || isInside(path, other);
    const std::string quoted = "texture file " + excerpt(path.string(), kQuotedPath);
    if (!allowed)
        throw InputError(where, what + ": " + quoted +
                                    " is outside the model's folder; allow its folder with "
                                    "--allow-path");
    std::string bytes;
    try {
        bytes = readInputFile(path.string(), m_limits.maxFileBytes);
    } catch (const InputError& e) {
        throw InputError(where, what + ": " + quoted + ": " + e.message());
    }
    if (std::find(m_files.begin(), m_files.end(), path.string()) == m_files.end())
        m_files.push_back(path.string()); // a file read as colour and as data is one input
    return decode(path.string(), bytes, path.string(), where, what, values);
}

std::shared_ptr<const Texture> ModelTextures::held(const std::string& key, const std::string& bytes,
                                                   const SourceLocation& where,
                                                   const std::string& what, TextureValues values) {
    if (auto found = m_decoded.find({key, values}); found != m_decoded.end())
        return found->second;
    return decode(key, bytes, key, where, what, values);
}

std::shared_ptr<const Texture>
ModelTextures::decode(const std::string& key, const std::string& bytes, const std::string& name,
                      const SourceLocation& where, const std::string& what, TextureValues values) {
    const std::uint64_t held = m_bytesBefore + m_bytes;
    const std::uint64_t left = m_limits.maxMemoryBytes > held ? m_limits.maxMemoryBytes - held : 0;
    std::shared_ptr<const Texture> texture;
    try {
        texture = std::make_shared<const Texture>(decodeTexture(bytes, name, values, left));
    } catch (const InputError& e) {
        throw InputError(where,
                         what + ": texture " + excerpt(name, kQuotedPath) + ": " + e.message());
    }
    m_bytes += Texture::bytes(std::uint64_t(texture->width()), std::uint64_t(texture->height()));
    m_decoded.emplace(std::pair{key, values}, texture);
    return texture;
}

} // namespace illum
