// The image textures a model file names (an MTL's map_Kd, a glTF's images): files found beside
// the file that names them, read only from the model's folder or an allowed one (--allow-path),
// each decoded once (as colour or as data) within what the memory limit leaves.
// In: a file name and the folder it is relative to, or an image's bytes held in the model.
// Out: a shared Texture, or an InputError at the place in the model that named it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/limits.h"
#include "texture/image_file.h"

namespace illum {

class ModelTextures {
public:
    /// `modelFolder`: the model file's folder; `bytesBefore`: what the scene and this model's
    /// loading hold already, which the textures' memory counts with against the limit.
    ModelTextures(std::filesystem::path modelFolder, const Limits& limits,
                  std::uint64_t bytesBefore);

    /// The image file `name`, relative to `folder` (a backslash is a folder separator, as in
    /// the files Windows exporters write). `what` says who names it ("map_Kd of material x"),
    /// `where` where; a file that is missing, outside the folders allowed, not a PNG or JPEG,
    /// or too large is an InputError there.
    std::shared_ptr<const Texture> file(const std::string& name,
                                        const std::filesystem::path& folder,
                                        const SourceLocation& where, const std::string& what,
                                        TextureValues values);

    /// An image the model holds itself (a glTF's data URI or buffer view), `key` naming it once.
    std::shared_ptr<const Texture> held(const std::string& key, const std::string& bytes,
                                        const SourceLocation& where, const std::string& what,
                                        TextureValues values);

    /// What the decoded textures hold (Texture::bytes), for the scene's memory count.
    std::uint64_t bytes() const { return m_bytes; }
    /// The files read, as opened, for the scene's inputs.
    const std::vector<std::string>& files() const { return m_files; }

private:
    std::shared_ptr<const Texture> decode(const std::string& key, const std::string& bytes,
                                          const std::string& name, const SourceLocation& where,
                                          const std::string& what, TextureValues values);

    std::filesystem::path m_folder;
    const Limits& m_limits;
    std::uint64_t m_bytesBefore, m_bytes = 0;
    std::map<std::pair<std::string, TextureValues>, std::shared_ptr<const Texture>> m_decoded;
    std::vector<std::string> m_files;
};

} // namespace illum
