// sinc-character: converts a glTF skinned mesh into the project's character format (.sincchar,
// sinc/io_character.h), or describes a character file: counts, height, bones, the retargeting
// map its bone names match and its limb lengths. Docs: models/characters/README.md.
//
//   sinc-character --gltf Mannequin.gltf --mesh Mannequin --licence "CC0 1.0" --out mannequin.sincchar
//   sinc-character --info models/characters/mannequin.sincchar
#include <cstdio>
#include <string>

#include "sinc/error.h"
#include "sinc/io_character.h"
#include "../tool_cli.h"

using namespace sinc;

namespace {

void describe(const Character& c) {
  std::printf("%s: %d vertices, %d triangles, %zu bones, %zu materials, %.3f m tall\n", c.name.c_str(),
              c.vertex_count(), c.triangle_count(), c.rig.bones.size(), c.materials.size(), character_height(c));
  std::printf("source: %s; licence: %s\n", c.source.c_str(), c.licence.empty() ? "(none given)" : c.licence.c_str());
  const RigMap map = detect_rig_map(c.rig);
  std::printf("retargeting map: %s\n", map.name.c_str());
  const auto& names = smpl_joint_names();
  for (int j = 0; j < kNumBodyJoints; ++j) {
    const int b = c.rig.index(map.bones[j]);
    if (b < 0) continue;
    const RigBone& bone = c.rig.bones[b];
    std::printf("  %-16s <- %-18s length %.3f m\n", names[j], bone.name.c_str(), (bone.tail - bone.head).norm());
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string gltf, mesh, out, info, licence, source;
  CLI::App app{"Converts a glTF skinned mesh into a SINC character file (.sincchar) or describes one.", "sinc-character"};
  auto* in = app.add_option("--gltf", gltf, "glTF 2.0 file (.gltf or .glb) with a skinned mesh");
  app.add_option("--mesh", mesh, "mesh or node name (default: the first skinned mesh)")->needs(in);
  app.add_option("--out", out, "character file to write")->needs(in);
  app.add_option("--licence", licence, "licence recorded in the file, e.g. \"CC0 1.0\"")->needs(in);
  app.add_option("--source", source, "where it came from, recorded in the file (default: the glTF file's name)")->needs(in);
  auto* describe_option = app.add_option("--info", info, "character file to describe");
  in->excludes(describe_option);
  if (const int code = sinc_tools::parse(app, argc, argv); code >= 0) return code;
  if (gltf.empty() == info.empty() || (!gltf.empty() && out.empty())) {
    std::fprintf(stderr, "sinc-character: give --gltf FILE --out FILE, or --info FILE (see --help)\n");
    return 2;
  }
  return sinc_tools::run("sinc-character", [&]() {
    if (!info.empty()) {
      describe(read_character(info));
      return 0;
    }
    Character c = character_from_gltf(gltf, mesh);
    c.licence = licence;
    if (!source.empty()) c.source = source;
    write_character(c, out);
    describe(read_character(out));
    std::printf("wrote %s\n", out.c_str());
    return 0;
  });
}
