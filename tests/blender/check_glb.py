# Blender as a test oracle for `facestyler export` (run: blender -b --python
# check_glb.py -- FILE.glb EXPECT.json). Imports the GLB with Blender's own
# glTF importer and checks what EXPECT.json asks: shape keys (names and count)
# on the skin, the armature's bones, the action's length, and that the skin
# deforms under jawOpen. Exits non-zero naming the first failure.
import json
import sys

import numpy

numpy.bool = bool  # Blender 3.4's glTF importer still calls numpy.bool (gone in numpy 1.24)

import bpy  # noqa: E402


def fail(message):
    print("FAIL: " + message)
    sys.stdout.flush()
    sys.exit(1)


argv = sys.argv[sys.argv.index("--") + 1:]
glb, expect = argv[0], json.load(open(argv[1]))
bpy.ops.wm.read_factory_settings(use_empty=True)
try:
    bpy.ops.import_scene.gltf(filepath=glb)
except Exception as e:  # the importer's own error, whole
    fail("Blender could not import %s: %s" % (glb, e))

# The skin: the mesh object whose mesh is "skin" (the importer may hang it
# under an empty of the node's name).
skin = next((o for o in bpy.data.objects if o.type == "MESH" and o.data.name == "skin"), None)
if skin is None:
    fail("no mesh named skin: %s" % [(o.name, o.type) for o in bpy.data.objects])
keys = skin.data.shape_keys.key_blocks if skin.data.shape_keys else []
names = [k.name for k in keys]
if len(names) != expect["skin_targets"] + 1:  # the Basis, then one a target
    fail("the skin has %d shape keys, expected %d and the Basis" % (len(names), expect["skin_targets"]))
missing = [n for n in expect["shape_keys"] if n not in names]
if missing:
    fail("shape keys missing: %s" % missing[:10])

armatures = [o for o in bpy.data.objects if o.type == "ARMATURE"]
if len(armatures) != 1:
    fail("expected one armature, found %d" % len(armatures))
bones = set(b.name for b in armatures[0].data.bones)
missing = [b for b in expect["bones"] if b not in bones]
if missing:
    fail("bones missing: %s" % missing[:10])
if len(bones) != len(expect["bones"]):
    fail("%d bones, expected %d" % (len(bones), len(expect["bones"])))

fps = bpy.context.scene.render.fps / bpy.context.scene.render.fps_base
actions = list(bpy.data.actions)
if not actions:
    fail("no action imported")
length = max(a.frame_range[1] - a.frame_range[0] for a in actions) / fps
want = (expect["frames"] - 1) / expect["fps"]
if abs(length - want) > 1.5 / fps:
    fail("the action lasts %.3f s, expected %.3f s" % (length, want))

# jawOpen: the chin goes down, the skull stays.
bpy.context.scene.frame_set(0)
for a in list(bpy.data.actions):  # the shape keys' own values, not the animation's
    bpy.data.actions.remove(a)
for k in keys:
    k.value = 0.0


def positions(obj):
    """A mesh object's vertices as Blender shows them (shape keys and armature applied), in world space."""
    deps = bpy.context.evaluated_depsgraph_get()
    mesh = obj.evaluated_get(deps).to_mesh()
    out = [obj.matrix_world @ v.co for v in mesh.vertices]
    obj.evaluated_get(deps).to_mesh_clear()
    return out


rest = positions(skin)
keys["jawOpen"].value = 1.0
bpy.context.view_layer.update()
moved = positions(skin)
motion = [(b - a).length for a, b in zip(rest, moved)]
top = max(p.z for p in rest)
largest = max(motion)
downward = max((a.z - b.z) for a, b in zip(rest, moved))
still_on_top = max(m for m, p in zip(motion, rest) if p.z > top - 0.05)
print("jawOpen: largest motion %.1f mm, %.1f mm down; the skull's top %.3f mm" %
      (largest * 1000, downward * 1000, still_on_top * 1000))
if downward < 0.005:
    fail("jawOpen moves the chin %.2f mm down (under 5 mm)" % (downward * 1000))
if still_on_top > 1e-4:
    fail("jawOpen moves the top of the head")
# The body: LeftArm turned 65 degrees down moves the left hand down and leaves
# the chest and the right arm where they were (Blender's Z up: glTF's Y).
if expect.get("body"):
    from mathutils import Matrix
    import math
    body = next((o for o in bpy.data.objects if o.type == "MESH" and o.data.name == "body"), None)
    if body is None:
        fail("no mesh named body")

    before = positions(body)
    arm = armatures[0]
    pb = arm.pose.bones["LeftArm"]
    head = pb.head.copy()
    pb.matrix = Matrix.Translation(head) @ Matrix.Rotation(math.radians(65), 4, "Y") @ Matrix.Translation(-head) @ pb.matrix
    bpy.context.view_layer.update()
    after = positions(body)
    hand = max((a.z - b.z) for a, b in zip(before, after) if a.x > 0.6)
    still = max(((a - b).length for a, b in zip(before, after) if a.x < -0.1 or (abs(a.x) < 0.08 and a.z < 1.2)), default=0)
    print("LeftArm down 65 degrees: the left hand %.0f mm lower; the right arm, the legs and the belly move %.3f mm" %
          (hand * 1000, still * 1000))
    if hand < 0.3:
        fail("posing LeftArm moves the hand only %.0f mm" % (hand * 1000))
    if still > 1e-4:
        fail("posing LeftArm moves the rest of the body")

print("blender: %s: %d shape keys, %d bones, %.2f s of animation: all checks passed" %
      (glb, len(names) - 1, len(bones), length))
