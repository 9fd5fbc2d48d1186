# `versor turntable --preview`: ffmpeg is run on the frames as display-view PNGs when it is on
# PATH (here a fake that records its arguments and writes the output file), the preview replaces
# nothing until it is complete, a failing ffmpeg is an error that says so, and without ffmpeg the
# run still succeeds with a warning, the frames and the contact sheet.
source "$(dirname "$0")/lib.sh"
DATA=$(realpath "$(dirname "$0")/../data/turntable")
cp "$DATA/offset_box.obj" box.obj

mkdir bin
cat >bin/ffmpeg <<'SH'
#!/bin/bash
# Records its arguments one per line, checks the input frames exist, writes the last argument.
printf '%s\n' "$@" >"$FAKE_FFMPEG_LOG"
for ((i = 1; i <= $#; i++)); do
    if [[ "${!i}" == "-i" ]]; then j=$((i + 1)); first=$(printf "${!j}" 0); [[ -s "$first" ]] || { echo "no $first" >&2; exit 3; }; fi
done
[[ -n "${FAKE_FFMPEG_FAIL:-}" ]] && { echo "fake ffmpeg: Unknown encoder 'libx264'" >&2; exit 1; }
echo "encoded" >"${!#}"
SH
chmod +x bin/ffmpeg
export FAKE_FFMPEG_LOG="$WORK/ffmpeg-args"
small=(--frames 3 --resolution 15x9 --spp 1 -q)

# MP4: H.264, yuv420p, even sizes (15x9 is odd both ways), at the scene's 24 fps.
PATH="$WORK/bin:$PATH" run_versor turntable box.obj "${small[@]}" --preview mp4
expect_status 0
expect_dir_holds renders/box-turntable box.json box.0001.exr box.0002.exr box.0003.exr box-contact-sheet.png box.mp4
[[ $(cat renders/box-turntable/box.mp4) == encoded ]] || fail "the preview is not what ffmpeg wrote"
args=$(tr '\n' ' ' <ffmpeg-args)
for want in "-framerate 24" "-c:v libx264" "-pix_fmt yuv420p" "pad=ceil(iw/2)*2:ceil(ih/2)*2" "-f mp4"; do
    [[ "$args" == *"$want"* ]] || fail "ffmpeg was not given \"$want\": $args"
done

# GIF: a palette made from the frames.
PATH="$WORK/bin:$PATH" run_versor turntable box.obj "${small[@]}" --preview gif --force
expect_status 0
[[ -f renders/box-turntable/box.gif ]] || fail "no GIF preview"
args=$(tr '\n' ' ' <ffmpeg-args)
[[ "$args" == *"palettegen"*"paletteuse"* && "$args" == *"-f gif"* ]] || fail "ffmpeg was not asked for a paletted GIF: $args"

# ffmpeg fails: an error quoting it; the old preview stays, no temporary folder is left.
FAKE_FFMPEG_FAIL=1 PATH="$WORK/bin:$PATH" run_versor turntable box.obj "${small[@]}" --preview gif --force
expect_status 1
expect_stderr_contains "failed with exit status 1"
expect_stderr_contains "Unknown encoder"
expect_dir_holds renders/box-turntable box.json box.0001.exr box.0002.exr box.0003.exr box-contact-sheet.png box.mp4 box.gif

# No ffmpeg on PATH: a warning, exit 0, frames and sheet written, no preview.
rm -r renders
PATH="$WORK/nothing-here" run_versor turntable box.obj "${small[@]}" --preview mp4
expect_status 0
expect_stderr_contains "warning: --preview mp4: ffmpeg is not installed"
expect_dir_holds renders/box-turntable box.json box.0001.exr box.0002.exr box.0003.exr box-contact-sheet.png
exit 0
