# `versor compare` on sequences and folders, with every output: frames matched by number (a
# frame one side lacks is a failure), folders matched by relative name, heat-maps, the HTML
# report (failures first, images embedded, names escaped), JSON to a file, and the statistical
# mode on real renders.
source "$(dirname "$0")/lib.sh"

grey() { oiiotool --pattern constant:color=$2,0.5,0.5 16x16 3 -d float -o "$1"; }
mkdir -p out ref
for f in 1 2 3; do grey out/a.000$f.exr 0.5; grey ref/a.000$f.exr 0.5; done
grey out/a.0002.exr 0.6   # frame 2 differs
grey ref/a.0004.exr 0.5   # frame 4 only in the reference

# Sequences, matched by frame number; the verdict per frame names frame, set and metric.
run_versor compare 'out/a.####.exr' 'ref/a.####.exr' --fail 0.01 --diff-out diffs --html report.html --json=report.json
expect_status 2
expect_stderr_contains "frame 1 (a.0001.exr): match"
expect_stderr_contains "frame 2 (a.0002.exr): failure: rgb: fail: 256 pixels (100%) over the fail threshold 0.01"
expect_stderr_matches "frame 4 \(a.0004.exr\): failure: .*a.0004.exr has no counterpart: the test frame is missing"
grep -qE '^a.0002.exr +rgb +failure' .stdout || fail "the table has no failing row for a.0002.exr: $(cat .stdout)"
grep -q '^4 pairs: 2 match, 2 failure; overall: failure' .stdout || fail "no summary line: $(cat .stdout)"

# One heat-map per compared pair, named after the test file, the size of the images.
expect_dir_holds diffs a.0001.diff.png a.0002.diff.png a.0003.diff.png
[[ $(oiiotool --info diffs/a.0002.diff.png) =~ "16 x "\ +"16, 3 channel" ]] || fail "heat-map: $(oiiotool --info diffs/a.0002.diff.png)"
# No difference is viridis' darkest colour (68, 1, 84); over twice the threshold its yellow.
# (viridis(1) = (0.993248, 0.906157, 0.143936) is 253, 231, 37 in 8 bits.)
expect_close_rgb() { oiiotool "$1" --printstats 2>/dev/null | grep -q "$2" || fail "$1: expected stats $2: $(oiiotool "$1" --printstats)"; }
expect_close_rgb diffs/a.0001.diff.png "Avg: 68.00 1.00 84.00 (of 255)"
expect_close_rgb diffs/a.0002.diff.png "Avg: 253.00 231.00 37.00 (of 255)"

# The HTML report: one file, thumbnails embedded, failures first, hover swap.
[[ -s report.html ]] || fail "no HTML report"
[[ $(grep -o 'data:image/png;base64,' report.html | wc -l) -ge 9 ]] || fail "the HTML report does not embed 3 images per compared pair"
grep -q 'src="http\|src="file\|src="/' report.html && fail "the HTML report refers to outside files"
first_failure=$(grep -bo 'frame 2 (a.0002.exr)' report.html | head -1 | cut -d: -f1)
first_match=$(grep -bo 'frame 1 (a.0001.exr)' report.html | head -1 | cut -d: -f1)
[[ $first_failure -lt $first_match ]] || fail "the HTML report does not put failures first"
grep -q '.swap:hover .reference' report.html || fail "no hover swap in the HTML report"
grep -q '"exit_code": 2' report.json || fail "report.json: $(head -20 report.json)"
ls -A | grep -q '\.tmp$' && fail "a temporary file was left: $(ls -A)"

# Folders: matched by relative name, sequences inside by frame number (padding may differ);
# a name with HTML in it is escaped.
mkdir -p A/shots B/shots 'A/x&<y>' 'B/x&<y>'
grey A/still.exr 0.5; grey B/still.exr 0.5
grey A/shots/b.001.exr 0.5; grey B/shots/b.0001.exr 0.5
grey 'A/x&<y>/c.exr' 0.5; grey 'B/x&<y>/c.exr' 0.5
run_versor compare A B --html folders.html
expect_status 0
expect_stderr_contains "frame 1 (shots/b.001.exr): match"
expect_stderr_contains "still.exr: match"
grep -q 'x&amp;&lt;y&gt;/c.exr' folders.html || fail "the HTML report does not escape file names"
grep -q 'x&<y>' folders.html && fail "the HTML report has an unescaped file name"

# --json alone prints the report on stdout instead of the table.
run_versor compare A/still.exr B/still.exr --json
expect_status 0
grep -q '"status": "match"' .stdout || fail "--json did not print JSON: $(cat .stdout)"

# Statistical mode on real renders: 8 spp against 512 spp of the same small scene passes, a
# plain threshold does not; the light 10% brighter fails.
write_small_scene scene.json
sed -i 's/"spp": 4 }/"spp": 4 }, "output": { "aovs": ["variance"], "pixel_type": "float" }/' scene.json
run_versor render scene.json --spp 512 --seed 100 -o stat/ref.exr -q
expect_status 0
run_versor render scene.json --spp 8 --seed 3 -o stat/test.exr -q
expect_status 0
run_versor compare stat/test.exr stat/ref.exr --statistical
expect_status 0
expect_stderr_contains "test.exr: match"
run_versor compare stat/test.exr stat/ref.exr --fail 0.01
expect_status 2
sed -i 's/"color": \[0.5, 0.6, 0.7\]/"color": [0.55, 0.66, 0.77]/' scene.json
run_versor render scene.json --spp 8 --seed 3 -o stat/brighter.exr -q
run_versor compare stat/brighter.exr stat/ref.exr --statistical
expect_status 2
expect_stderr_contains "rgb: statistical-"

# A reference too noisy to judge by is refused, saying what it needs: fewer samples than the
# test (and fewer than 64).
run_versor render scene.json --spp 32 --seed 101 -o stat/noisy.exr -q
expect_status 0
run_versor render scene.json --spp 48 --seed 4 -o stat/more.exr -q
expect_status 0
run_versor compare stat/more.exr stat/noisy.exr --statistical
expect_status 2
expect_stderr_contains "noisy.exr has 32 samples per pixel, too noisy to judge by: the statistical test needs a reference of at least 64 samples per pixel and at least as many as the test (48)"

# An alpha only one image has is compared against 1 (opaque), and said so; idiff fails the pair too.
mkdir -p alpha
oiiotool --pattern constant:color=0.5,0.5,0.5,0.25 16x16 4 -d float -o alpha/rgba.exr
oiiotool --pattern constant:color=0.5,0.5,0.5 16x16 3 -d float -o alpha/rgb.exr
run_versor compare alpha/rgba.exr alpha/rgb.exr
expect_status 2
expect_stderr_contains "rgba.exr: failure: A: fail: 256 pixels (100%) over the fail threshold"
expect_stderr_contains "(note: alpha/rgb.exr has no alpha channel A: compared against A = 1 (opaque; idiff would use 0))"
if idiff alpha/rgba.exr alpha/rgb.exr >/dev/null; then fail "idiff passed an alpha only one image has"; fi
