# bench_cycles_scene.py — the canonical scene of `pbrview bench trace` rebuilt in Blender's Cycles,
# run by `pbrview bench cycles` as
#   blender -b --factory-startup -noaudio --python bench_cycles_scene.py -- ARGS
# It renders the scene once per requested sample count (seeded, no denoising, no clamping, no
# glossy filter, no adaptive sampling: Cycles as an unbiased path tracer like ours), writes each
# to OUT/cycles_<spp>_<seed>.exr and prints one line per render:
#   PBRVIEW_CYCLES spp=<n> seed=<s> seconds=<wall time> cpu=<process CPU time> file=<path>
# pbrview reads the EXRs back and computes every metric itself (diff/diff_metrics.h).
#
# Axes: pbrview's world is right-handed, +Y up, and its equirect has u = 0.5 + atan2(x, -z) / 2pi
# (shaders/shared/equirect.glsl). Blender's is +Z up, and Cycles' environment texture has
# u = 0.5 - atan2(y, x) / 2pi (its direction_to_equirectangular). The rotation
# (x, y, z) -> (-z, -x, y) takes one to the other, so pbrview's camera at (0, 0, d) looking at -Z
# with +Y up is Blender's camera at (-d, 0, 0) looking at +X with +Z up, and the map needs no
# rotation.
import argparse
import json
import math
import sys
import time

import bpy


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="bench_cycles_scene.py")
    p.add_argument("--env", required=True, help="equirect .exr/.hdr")
    p.add_argument("--material", required=True, help="pbrview material as JSON text")
    p.add_argument("--out", required=True, help="folder for the EXRs")
    p.add_argument("--size", type=int, default=128)
    p.add_argument("--distance", type=float, default=4.2)
    p.add_argument("--fov", type=float, default=30.0, help="vertical, degrees")
    p.add_argument("--threads", type=int, default=0, help="0 = Blender's automatic count")
    p.add_argument("--segments", type=int, default=256, help="UV sphere segments (rings: half)")
    p.add_argument("--render", action="append", default=[], metavar="SPP:SEED",
                   help="one render; repeatable")
    return p.parse_args(argv)


def principled_from(material, node):
    """pbrview's Disney parameters on Blender 3.4's Principled BSDF, which implements the same
    Burley 2012/2015 model (its inputs carry the same names). Clearcoat gloss maps to Blender's
    clearcoat roughness as Burley's alpha = mix(0.1, 0.001, gloss) = roughness^2."""
    inputs = node.inputs
    base = material.get("baseColor", [0.8, 0.8, 0.8])
    inputs["Base Color"].default_value = (base[0], base[1], base[2], 1.0)
    for key, name in (("metallic", "Metallic"), ("roughness", "Roughness"),
                      ("specular", "Specular"), ("specularTint", "Specular Tint"),
                      ("anisotropic", "Anisotropic"), ("sheen", "Sheen"),
                      ("sheenTint", "Sheen Tint"), ("clearcoat", "Clearcoat"),
                      ("transmission", "Transmission"), ("ior", "IOR")):
        defaults = {"roughness": 0.5, "specular": 0.5, "sheenTint": 0.5, "ior": 1.5}
        inputs[name].default_value = float(material.get(key, defaults.get(key, 0.0)))
    gloss = float(material.get("clearcoatGloss", 1.0))
    inputs["Clearcoat Roughness"].default_value = math.sqrt(0.1 + (0.001 - 0.1) * gloss)
    # Burley's subsurface in pbrview is the flattened (Hanrahan-Krueger) diffuse, not a random
    # walk; Blender's Principled has no such mode, so a material with subsurface is refused by
    # the caller rather than compared against a different model.
    inputs["Subsurface"].default_value = 0.0
    # pbrview compensates the GGX lobes' multiple scattering (Kulla-Conty): Cycles' closest
    # equivalent is its multiscatter GGX.
    node.distribution = "MULTI_GGX"


def build_scene(args, material):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    cycles = scene.cycles
    cycles.device = "CPU"
    cycles.use_adaptive_sampling = False
    cycles.use_denoising = False
    cycles.sample_clamp_direct = 0.0
    cycles.sample_clamp_indirect = 0.0
    cycles.blur_glossy = 0.0
    cycles.caustics_reflective = True
    cycles.caustics_refractive = True
    cycles.pixel_filter_type = "BOX"  # pbrview's film: a box over the pixel
    cycles.filter_width = 1.0
    scene.render.resolution_x = scene.render.resolution_y = args.size
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = True  # alpha = coverage; rgb of misses 0 (premultiplied)
    scene.render.use_persistent_data = True
    if args.threads > 0:
        scene.render.threads_mode = "FIXED"
        scene.render.threads = args.threads
    scene.view_settings.view_transform = "Standard"
    settings = scene.render.image_settings
    settings.file_format = "OPEN_EXR"
    settings.color_depth = "32"
    settings.color_mode = "RGBA"
    settings.exr_codec = "ZIP"

    world = bpy.data.worlds.new("environment")
    scene.world = world
    world.use_nodes = True
    nodes = world.node_tree.nodes
    nodes.clear()
    texture = nodes.new("ShaderNodeTexEnvironment")
    texture.image = bpy.data.images.load(args.env)
    texture.interpolation = "Linear"  # pbrview's tracer reads the map bilinearly too
    background = nodes.new("ShaderNodeBackground")
    output = nodes.new("ShaderNodeOutputWorld")
    world.node_tree.links.new(texture.outputs["Color"], background.inputs["Color"])
    world.node_tree.links.new(background.outputs["Background"], output.inputs["Surface"])
    world.cycles.sampling_method = "AUTOMATIC"  # importance-sampled map, as pbrview's

    bpy.ops.mesh.primitive_uv_sphere_add(segments=args.segments, ring_count=args.segments // 2,
                                         radius=1.0, location=(0.0, 0.0, 0.0))
    sphere = bpy.context.active_object
    bpy.ops.object.shade_smooth()
    shader = bpy.data.materials.new("pbrview")
    shader.use_nodes = True
    principled_from(material, shader.node_tree.nodes["Principled BSDF"])
    sphere.data.materials.append(shader)

    camera_data = bpy.data.cameras.new("camera")
    camera_data.sensor_fit = "VERTICAL"
    camera_data.angle = math.radians(args.fov)
    camera = bpy.data.objects.new("camera", camera_data)
    scene.collection.objects.link(camera)
    camera.location = (-args.distance, 0.0, 0.0)
    camera.rotation_euler = (math.pi / 2, 0.0, -math.pi / 2)  # look down +X, +Z up
    scene.camera = camera
    return scene


def main():
    args = parse_args()
    material = json.loads(args.material)
    scene = build_scene(args, material)
    for request in args.render:
        spp, seed = (int(v) for v in request.split(":"))
        scene.cycles.samples = spp
        scene.cycles.seed = seed
        path = "%s/cycles_%d_%d.exr" % (args.out, spp, seed)
        scene.render.filepath = path
        start, cpu_start = time.perf_counter(), time.process_time()  # all threads' CPU time
        bpy.ops.render.render(write_still=True)
        seconds, cpu = time.perf_counter() - start, time.process_time() - cpu_start
        print("PBRVIEW_CYCLES spp=%d seed=%d seconds=%.4f cpu=%.4f file=%s"
              % (spp, seed, seconds, cpu, path), flush=True)


main()
