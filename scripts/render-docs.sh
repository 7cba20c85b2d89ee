#!/usr/bin/env bash
# Renders every image of the docs pages into docs/images/ with the chapter executables, and
# rewrites the pages' parameter tables from them (scripts/param-tables.sh):
#   scripts/render-docs.sh            builds the chapters that exist, then renders
#   SKIP_BUILD=1 scripts/render-docs.sh   renders with the binaries already in build/bin/
#   scripts/render-docs.sh 07 08      only those chapters' images (and their comparisons with
#                                     the chapter before them)
# Every image is one headless frame at a fixed time, so the same build on the same driver
# gives the same files byte for byte. A chapter whose executable does not exist yet is
# skipped. To add an image, add a line to the list below (or to `crops`, for a detail cut out
# of a larger frame).
# Every page from 02 on also opens with its chapter beside the one before it, above and below:
# docs/images/compare_PP_NN_above.png and _below.png, made by scripts/compare.sh for every
# chapter there is (nothing to add for a new chapter).
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

# The chapters asked for (none: all of them).
only=" $* "
wanted() { [ "$only" = "  " ] || [[ "$only" == *" $1 "* ]]; }

time_fixed=2    # seconds on the animation clock (the golden images use the same)
out="$repo/docs/images"

# chapter  output file          size     arguments after --headless --time --size
# (thumb_NN.png, 320x180: the chapter's default view, for docs/README.md)
images="
01  thumb_01.png            320x180  --view front
01  01_scene.png            640x360  --view front
01  01_ambient.png          640x360  --set shading.terms=ambient
01  01_diffuse.png          640x360  --set shading.terms=diffuse
01  01_specular.png         640x360  --set shading.terms=specular
01  01_specular_blinn.png   640x360  --set shading.terms=specular --set shading.model=blinn-phong
01  01_specular_blinn_x1.png 640x360 --set shading.terms=specular --set shading.model=blinn-phong --set shading.blinnScale=1
01  01_ui.png               960x540  --ui
02  thumb_02.png            320x180  --set passes.insets=off
02  02_above.png            640x360  --view above
02  02_below.png            640x360  --view below
02  02_above_reflection.png 640x360  --view above --set water.reflectivity=1 --set water.tintStrength=0 --set passes.insets=off
02  02_above_refraction.png 640x360  --view above --set water.reflectivity=0 --set water.tintStrength=0 --set passes.insets=off
02  02_below_reflection.png 640x360  --view below --set water.reflectivity=1 --set water.tintStrength=0 --set passes.insets=off
02  02_below_refraction.png 640x360  --view below --set water.reflectivity=0 --set water.tintStrength=0 --set passes.insets=off
02  02_reflection_scale.png 640x360  --view above --set passes.reflectionScale=0.15 --set water.reflectivity=1 --set water.tintStrength=0 --set passes.insets=off
03  thumb_03.png            320x180
03  03_panels.png           1280x720 --view above
03  03_zoom8.png            640x360  --set noise.zoom=8
03  03_slice_half.png       640x360  --set noise.slice=0.5
03  03_slice_end.png        640x360  --set noise.slice=1
03  03_water.png            640x360  --set noise.panels=off
03  03_tiles.png            640x360  --set noise.panels=off --set noise.tiles=3
03  03_below.png            640x360  --view below --set noise.panels=off
04  thumb_04.png            320x180
04  04_above.png            640x360  --view above
04  04_below.png            640x360  --view below
04  04_plot.png             1280x720 --set waves.slicePanel=off
04  04_wireframe.png        640x360  --set waves.wireframe=on --set waves.grid=24 --set waves.height=0.5 --set waves.weight=1 --set waves.plot=off --set waves.slicePanel=off
04  04_seam.png             640x360  --set noise.tiles=2 --set waves.weight=1 --set noise.onWater=1 --set waves.displace=off --set waves.plot=off --set waves.slicePanel=off
04  04_seam_tileable.png    640x360  --set noise.tiles=2 --set waves.weight=1 --set noise.onWater=1 --set waves.displace=off --set waves.plot=off --set waves.slicePanel=off --set waves.tileable=on
04  04_weight0.png          640x360  --set waves.weight=0 --set waves.plot=off
04  04_weight_half.png      640x360  --set waves.weight=0.5 --set waves.plot=off
04  04_weight1.png          640x360  --set waves.weight=1 --set waves.plot=off
04  04_calm.png             640x360  --set waves.preset=calm
04  04_choppy.png           640x360  --set waves.preset=choppy
05  thumb_05.png            320x180
05  05_above.png            640x360  --view above
05  05_below.png            640x360  --view below
05  05_top.png              640x360  --view top
05  05_up.png               640x360  --view up
05  05_up_low_water.png     640x360  --view up --set water.height=-0.6
05  05_glints.png           1280x720 --view above
05  05_strength1.png        640x360  --set normals.strength=1
05  05_normals_threePoint.png 640x360 --view top --set normals.view=normals
05  05_normals_forward.png  640x360  --view top --set normals.view=normals --set normals.method=forward
05  05_normals_central.png  640x360  --view top --set normals.view=normals --set normals.method=central
05  05_normals_analytic.png 640x360  --view top --set normals.view=normals --set normals.method=analytic
05  05_normals_step8.png    640x360  --view top --set normals.view=normals --set normals.step=8
05  05_error_threePoint.png 640x360  --view top --set normals.view=error --set waves.weight=1
05  05_error_forward.png    640x360  --view top --set normals.view=error --set waves.weight=1 --set normals.method=forward
05  05_error_central.png    640x360  --view top --set normals.view=error --set waves.weight=1 --set normals.method=central
05  05_error_analytic.png   640x360  --view top --set normals.view=error --set waves.weight=1 --set normals.method=analytic
05  05_error_tileable.png   640x360  --view top --set normals.view=error --set waves.weight=1 --set normals.method=central --set waves.tileable=on
05  05_error_turbulence.png 640x360  --view top --set normals.view=error --set normals.method=central
06  thumb_06.png            320x180
06  06_above.png            640x360  --view above
06  06_above_all.png        640x360  --view above --set fresnel.plot=off
06  06_above_nodistortion.png 640x360 --view above --set fresnel.plot=off --set distortion.strength=0
06  06_above_nofog.png      640x360  --view above --set fresnel.plot=off --set fog.model=off --set underwater.model=off
06  06_below_all.png        640x360  --view below --set fresnel.plot=off
06  06_below_nofog.png      640x360  --view below --set fresnel.plot=off --set fog.model=off --set underwater.model=off
06  06_textbook_below.png   640x360  --view below --set fresnel.plot=off --set distortion.model=textbook
06  06_weight_flat.png      640x360  --set fresnel.plot=off --set fresnel.view=weight --set waves.height=0
06  06_weight.png           640x360  --set fresnel.plot=off --set fresnel.view=weight
06  06_weight_textbook.png  640x360  --set fresnel.plot=off --set fresnel.view=weight --set fresnel.model=textbook
06  06_up_flat.png          640x360  --view up --set fresnel.plot=off --set waves.height=0
06  06_up_weight.png        640x360  --view up --set fresnel.plot=off --set waves.height=0 --set fresnel.view=weight
06  06_fog_linear.png       640x360  --set fresnel.plot=off --set fog.model=linear
06  06_fog_exp.png          640x360  --set fresnel.plot=off --set fog.model=exp
06  06_sky_height0.png      640x360  --set fresnel.plot=off --set fog.skyHeight=0
06  06_underwater_fog.png   640x360  --view below --set fresnel.plot=off --set underwater.model=fog
06  06_underwater_x6.png    640x360  --view below --set fresnel.plot=off --set underwater.absorption=6
07  thumb_07.png            320x180
07  07_above.png            640x360  --view above
07  07_below.png            640x360  --view below
07  07_surface.png          640x360  --view surface
07  07_below_sun_straight.png 640x360 --view below --set sunlight.refracted=off
07  07_waterline.png        640x360  --view surface --set float.model=follow --set fresnel.view=weight
08  thumb_08.png            320x180
08  08_above.png            1280x720 --view above
08  08_below.png            1280x720 --view below
08  08_compare_above.png    640x360  --view above --set caustics.compare=on
08  08_compare_below.png    640x360  --view below --set caustics.compare=on
08  08_top_photons.png      640x360  --view top --set caustics.model=photons
08  08_top_photons_flat.png 640x360  --view top --set caustics.model=photons --set waves.height=0
08  08_top_photons_noshadows.png 640x360 --view top --set caustics.model=photons --set caustics.shadows=off
# Before and after: a scene after the course paper (its waves, steep normals, noise on the
# water, the bands, no sun shadows, no anti-aliasing) and the finished chapter (defaults).
08  08_before_above.png     640x360  --view above --set normals.strength=4 --set noise.onWater=0.8 --set waves.preset=paper --set caustics.model=bands --set shadows.sun=off --set antialias=off --set underwater.absorption=2 --set underwater.fogColor=0.06,0.3,0.36
08  08_before_top.png       640x360  --view top --set normals.strength=4 --set noise.onWater=0.8 --set waves.preset=paper --set caustics.model=bands --set shadows.sun=off --set antialias=off --set underwater.absorption=2 --set underwater.fogColor=0.06,0.3,0.36
08  08_before_below.png     640x360  --view below --set normals.strength=4 --set noise.onWater=0.8 --set waves.preset=paper --set caustics.model=bands --set shadows.sun=off --set antialias=off --set underwater.absorption=2 --set underwater.fogColor=0.06,0.3,0.36
08  08_before_up.png        640x360  --view up --set normals.strength=4 --set noise.onWater=0.8 --set waves.preset=paper --set caustics.model=bands --set shadows.sun=off --set antialias=off --set underwater.absorption=2 --set underwater.fogColor=0.06,0.3,0.36
08  08_after_above.png      640x360  --view above
08  08_after_top.png        640x360  --view top
08  08_after_below.png      640x360  --view below
08  08_after_up.png         640x360  --view up
# (the dive's frames give their own --time, which overrides the fixed one)
08  08_dive_t0.png          640x360  --view dive --time 0
08  08_dive_t2_85.png       640x360  --view dive --time 2.85
08  08_dive_t3.png          640x360  --view dive --time 3
08  08_dive_t3_001.png      640x360  --view dive --time 3.001
08  08_dive_t6.png          640x360  --view dive --time 6
"

# Details: a part of a larger frame, where a page needs a close look (the rectangle X,Y,W,H
# in the frame's pixels, cut out by tools/image_compose).
# chapter  output file          size     rectangle        arguments after --headless --time --size
crops="
06  06_plot_above.png       1280x720 816,6,464,204    --set fresnel.model=textbook
06  06_plot_below.png       1280x720 816,6,464,204    --view up
06  06_fade_off.png         1280x720 340,220,640,260  --set fresnel.plot=off --set waves.height=0.5 --set distortion.strength=0.1 --set distortion.fade=off
06  06_fade_on.png          1280x720 340,220,640,260  --set fresnel.plot=off --set waves.height=0.5 --set distortion.strength=0.1
06  06_floor_none.png       1280x720 360,120,560,480  --view top --set fresnel.plot=off --set fresnel.model=constant --set water.reflectivity=0 --set water.tintStrength=0 --set lighting.specular=0 --set noise.onWater=0 --set distortion.strength=0
06  06_floor_projective.png 1280x720 360,120,560,480  --view top --set fresnel.plot=off --set fresnel.model=constant --set water.reflectivity=0 --set water.tintStrength=0 --set lighting.specular=0 --set noise.onWater=0
06  06_floor_textbook.png   1280x720 360,120,560,480  --view top --set fresnel.plot=off --set fresnel.model=constant --set water.reflectivity=0 --set water.tintStrength=0 --set lighting.specular=0 --set noise.onWater=0 --set distortion.model=textbook
08  08_bands_sharpness1.png 1280x720 500,420,640,300  --view below --set caustics.model=bands --set caustics.sharpness=1
08  08_bands_sharpness4.png 1280x720 500,420,640,300  --view below --set caustics.model=bands
08  08_bands_sharpness16.png 1280x720 500,420,640,300 --view below --set caustics.model=bands --set caustics.sharpness=16
08  08_bands_frequency2.png 1280x720 500,420,640,300  --view below --set caustics.model=bands --set caustics.frequency=2
08  08_bands_frequency32.png 1280x720 500,420,640,300 --view below --set caustics.model=bands --set caustics.frequency=32
08  08_photons_grid96.png   1280x720 350,80,580,584   --view top --set caustics.model=photons
08  08_photons_grid32.png   1280x720 350,80,580,584   --view top --set caustics.model=photons --set caustics.grid=32
08  08_photons_resolution64.png 1280x720 350,80,580,584 --view top --set caustics.model=photons --set caustics.resolution=64
"

# The executable of chapter NN (build/bin/chNN_name), or nothing if it is not built.
executable() {
    local exe
    for exe in "$build/bin/ch$1"_*; do
        if [ -x "$exe" ]; then
            echo "$exe"
            return
        fi
    done
}

# Each chapter is built on its own: one that does not build is reported and its images are
# skipped (an old binary of it is not used), and the script fails at the end.
failed=""
if [ "${SKIP_BUILD:-0}" != 1 ]; then
    prepare
    for dir in "$repo"/chapters/[0-9][0-9]_*/; do
        [ -d "$dir" ] || continue
        name="$(basename "$dir")"
        wanted "${name:0:2}" || continue
        if ! cmake --build "$build" --target "ch$name" -j 2; then
            echo "render-docs: chapter $name does not build; its images are skipped" >&2
            failed="$failed ${name:0:2}"
        fi
    done
    cmake --build "$build" --target image_compose docs_figures light_ramps -j 2
fi

mkdir -p "$out"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
rendered=0
skipped=""
while read -r chapter file size args; do
    case "$chapter" in "" | "#"*) continue ;; esac
    wanted "$chapter" || continue
    case " $failed " in *" $chapter "*) continue ;; esac
    exe="$(executable "$chapter")"
    if [ -z "$exe" ]; then
        case " $skipped " in *" $chapter "*) ;; *) skipped="$skipped $chapter" ;; esac
        continue
    fi
    # shellcheck disable=SC2086 # the arguments are words on purpose
    if ! with_display "$exe" --headless --time "$time_fixed" --size "$size" $args \
        --screenshot "$tmp/$file" >/dev/null; then
        echo "render-docs: docs/images/$file failed (the message above says why); kept the old one" >&2
        case " $failed " in *" $chapter "*) ;; *) failed="$failed $chapter" ;; esac
        continue
    fi
    mv "$tmp/$file" "$out/$file"  # only a complete image replaces the old one
    echo "docs/images/$file  ($size, $(basename "$exe")${args:+ $args})"
    rendered=$((rendered + 1))
done <<<"$images"

while read -r chapter file size rectangle args; do
    case "$chapter" in "" | "#"*) continue ;; esac
    wanted "$chapter" || continue
    case " $failed " in *" $chapter "*) continue ;; esac
    exe="$(executable "$chapter")"
    if [ -z "$exe" ]; then
        case " $skipped " in *" $chapter "*) ;; *) skipped="$skipped $chapter" ;; esac
        continue
    fi
    # shellcheck disable=SC2086 # the arguments are words on purpose
    if ! with_display "$exe" --headless --time "$time_fixed" --size "$size" $args \
        --screenshot "$tmp/frame_$file" >/dev/null ||
        ! "$build/bin/image_compose" crop "$tmp/frame_$file" ${rectangle//,/ } "$tmp/$file" \
            >/dev/null; then
        echo "render-docs: docs/images/$file failed (the message above says why); kept the old one" >&2
        case " $failed " in *" $chapter "*) ;; *) failed="$failed $chapter" ;; esac
        continue
    fi
    mv "$tmp/$file" "$out/$file"
    echo "docs/images/$file  ($size, $rectangle of it, $(basename "$exe")${args:+ $args})"
    rendered=$((rendered + 1))
done <<<"$crops"

# The drawn figures (SVG, tools/docs_figures.cpp): chapter 02's cameras and clip planes from
# the side, chapter 08's bands against the noise value; no GL, the same bytes every time.
if [ -x "$build/bin/docs_figures" ]; then
    "$build/bin/docs_figures" "$out" | sed 's|^wrote .*/docs/images/|docs/images/|'
else
    echo "render-docs: build/bin/docs_figures is not built; the drawn figures are kept" >&2
fi

# Page 01's figure on linear light (tools/light_ramps).
if wanted 01 && [ -x "$build/bin/light_ramps" ]; then
    if "$build/bin/light_ramps" "$tmp/01_linear_light.png" >/dev/null; then
        mv "$tmp/01_linear_light.png" "$out/01_linear_light.png"
        echo "docs/images/01_linear_light.png  (light_ramps)"
        rendered=$((rendered + 1))
    else
        echo "render-docs: docs/images/01_linear_light.png failed; kept the old one" >&2
        failed="$failed 01"
    fi
fi

# Strips: one view at several times, side by side under labels naming each time (made with
# tools/image_compose), each frame cut to a rectangle first ("-": the whole frame).
# chapter  output file       view     size     crop x,y,w,h    times (seconds)
strips="
07  07_strip_top.png        top      640x360  170,36,300,300  2 3.5708 5.1416 6.7124 8.2832
07  07_strip_surface.png    surface  320x180  -               2 2.5 3 3.5
"
compose="$build/bin/image_compose"
while read -r chapter file view size crop times; do
    case "$chapter" in "" | "#"*) continue ;; esac
    wanted "$chapter" || continue
    case " $failed " in *" $chapter "*) continue ;; esac
    exe="$(executable "$chapter")"
    if [ -z "$exe" ] || [ ! -x "$compose" ]; then
        case " $skipped " in *" $chapter "*) ;; *) skipped="$skipped $chapter" ;; esac
        continue
    fi
    panels=()
    made=1
    for t in $times; do
        frame="$tmp/frame_$t.png"
        if ! with_display "$exe" --headless --time "$t" --size "$size" --view "$view" \
            --screenshot "$frame" >/dev/null; then
            made=0
            break
        fi
        if [ "$crop" != "-" ]; then
            IFS=, read -r x y w h <<<"$crop"
            if ! "$compose" crop "$frame" "$x" "$y" "$w" "$h" "$tmp/cut_$t.png" >/dev/null; then
                made=0
                break
            fi
            frame="$tmp/cut_$t.png"
        fi
        panels+=("t = $t s" "$frame")
    done
    if [ "$made" = 1 ] && "$compose" side-by-side "$tmp/$file" "${panels[@]}" >/dev/null; then
        mv "$tmp/$file" "$out/$file"
        echo "docs/images/$file  ($view at t = ${times// /, } s, side by side)"
        rendered=$((rendered + 1))
    else
        echo "render-docs: docs/images/$file failed; kept the old one" >&2
        case " $failed " in *" $chapter "*) ;; *) failed="$failed $chapter" ;; esac
    fi
done <<<"$strips"

# The comparisons that open the pages: each chapter beside the one before it, from above and
# below. A chapter without that view (chapter 01 has no water) shows its default one.
previous=""
for dir in "$repo"/chapters/[0-9][0-9]_*/; do
    [ -d "$dir" ] || continue
    this="$(basename "$dir")"
    this="${this:0:2}"
    if [ -n "$previous" ] && wanted "$this"; then
        previous_exe="$(executable "$previous")"
        this_exe="$(executable "$this")"
        if [ -z "$previous_exe" ] || [ -z "$this_exe" ] ||
            [[ " $failed " == *" $previous "* || " $failed " == *" $this "* ]]; then
            case " $skipped " in *" $this "*) ;; *) skipped="$skipped $this" ;; esac
        else
            previous_views=" $("$previous_exe" --help | sed -n 's/^views: *//p') "
            for view in above below; do
                if [[ "$previous_views" == *" $view "* ]]; then
                    views=(--view "$view")
                else
                    views=(--view "$this=$view")
                fi
                file="compare_${previous}_${this}_${view}.png"
                if SKIP_BUILD=1 WATER_BUILD_DIR="$build" "$repo/scripts/compare.sh" "$previous" \
                    "$this" "${views[@]}" --time "$time_fixed" --size 640x360 \
                    -o "$tmp/$file" >/dev/null; then
                    mv "$tmp/$file" "$out/$file"
                    echo "docs/images/$file  (scripts/compare.sh $previous $this ${views[*]})"
                    rendered=$((rendered + 1))
                else
                    echo "render-docs: docs/images/$file failed; kept the old one" >&2
                    case " $failed " in *" $this "*) ;; *) failed="$failed $this" ;; esac
                fi
            done
        fi
    fi
    previous="$this"
done

echo "rendered $rendered images into docs/images/"
# The parameter tables of the pages, from the same binaries.
if ! SKIP_BUILD=1 bash "$repo/scripts/param-tables.sh"; then
    failed="$failed tables"
fi
if [ -n "$skipped" ]; then
    echo "skipped chapters not built yet:$skipped"
fi
if [ -n "$failed" ]; then
    echo "render-docs: chapters that failed to build or render (or the tables):$failed" >&2
    exit 1
fi
