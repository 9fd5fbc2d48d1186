# Two workers started together on the same batch and the same output folder (as two machines
# sharing a network folder would be) render each frame exactly once between them: each frame
# is claimed before it renders. Nothing is left behind but the frames and the reports.
source "$(dirname "$0")/lib.sh"

cat >spin.json <<'JSON'
{
  "animation": { "first_frame": 1, "last_frame": 10 },
  "camera": { "position": [0, 1, 4], "look_at": [0, 0.5, 0] },
  "film": { "resolution": [48, 48], "spp": 32 },
  "output": { "path": "out/spin.####.exr" },
  "materials": { "white": { "type": "diffuse", "albedo": [0.8, 0.8, 0.8] } },
  "objects": [ { "shape": "rectangle", "material": "white", "scale": 6 },
               { "shape": "box", "material": "white", "translation": [0, 0.5, 0], "spin": { "turns": 1 } } ],
  "environment": { "color": [1, 1, 1] }
}
JSON

"$VERSOR" batch spin.json --resume --threads 1 --report one.json >one.out 2>one.err &
first=$!
"$VERSOR" batch spin.json --resume --threads 1 --report two.json >two.out 2>two.err &
second=$!
set +e
wait $first
status_one=$?
wait $second
status_two=$?
set -e
[[ $status_one == 0 && $status_two == 0 ]] || { cat one.err two.err >&2; fail "the workers exited with $status_one and $status_two"; }

rendered_frames() {
    # The output of every frame a report says was rendered.
    grep -B3 '"status": "rendered"' "$1" | sed -n 's/.*"frame": \([0-9]*\).*/\1/p'
}
all=$( (rendered_frames one.json; rendered_frames two.json) | sort -n)
[[ $(wc -l <<<"$all") == 10 ]] || fail "the two workers rendered $(wc -l <<<"$all") frames between them, expected 10: $all"
[[ -z $(uniq -d <<<"$all") ]] || fail "frames rendered twice: $(uniq -d <<<"$all" | tr '\n' ' ')"
expect_dir_holds out spin.0001.exr spin.0002.exr spin.0003.exr spin.0004.exr spin.0005.exr spin.0006.exr \
    spin.0007.exr spin.0008.exr spin.0009.exr spin.0010.exr
echo "worker one rendered $(rendered_frames one.json | wc -l), worker two $(rendered_frames two.json | wc -l)"
exit 0
