# Inputs that used to crash versor (std::terminate, SIGABRT) end in a message and exit 1, and
# nothing is left half-written: an image too large for the memory there is, a file name that is
# not UTF-8 (Latin-1) in the JSON versor writes, a path the OS refuses, and scenes that fail while
# a batch is planned or rendered, which fail alone while the others render.
# Usage: no_crash.sh VERSOR_EXE KIND
source "$(dirname "$0")/lib.sh"
KIND=${2:?usage: $0 VERSOR_EXE KIND}

# A crash is the defect under test: say so rather than only "expected status 1, found 134".
expect_no_crash() {
    ((STATUS < 128)) || fail "versor was killed by signal $((STATUS - 128))"
}
# The JSON file parses (any byte that is not UTF-8 was replaced, not left to break it).
expect_valid_json() {
    python3 -c 'import json, sys; json.load(open(sys.argv[1], encoding="utf-8"))' "$1" ||
        fail "$1 is not valid UTF-8 JSON"
}
latin1=$(printf 'caf\xe9')  # "café" in Latin-1: the byte E9 alone is not UTF-8

case "$KIND" in
    render_huge_resolution)  # 65536x65536: 4.3 billion pixels, about 256 GiB
        mkdir out
        write_small_scene scene.json
        run_versor render scene.json -o out/frame.exr --resolution 65536x65536
        expect_no_crash
        expect_status 1
        expect_stderr_matches '^versor: error: a 65536x65536 frame needs about [0-9.]+ GiB of memory .*, and [0-9.]+ [GMK]iB is available'
        expect_empty_dir out ;;
    scene_huge_resolution)  # the scene's own [46341, 46341], just over 2^31 pixels
        mkdir out
        write_small_scene scene.json
        sed -i 's/"resolution": \[16, 16\]/"resolution": [46341, 46341]/' scene.json
        run_versor render scene.json -o out/frame.exr
        expect_no_crash
        expect_status 1
        expect_stderr_contains "a 46341x46341 frame needs about"
        expect_empty_dir out ;;
    batch_huge_resolution)  # the scene too large fails alone, making no folder; the other renders
        write_spin small 1
        write_spin huge 1 46341
        sed -i 's|out/huge|hugeout/huge|' huge.json
        run_versor batch small.json huge.json -q
        expect_no_crash
        expect_status 1
        expect_dir_holds out small.0001.exr
        [[ ! -e hugeout ]] || fail "the failed scene left its output folder behind"
        expect_valid_json batch-report.json
        grep -q '"state": "finished"' batch-report.json || fail "the report was not finished"
        grep -q 'a 46341x46341 frame needs about' batch-report.json || fail "the report does not say why huge.json failed" ;;
    batch_spin_fails_alone)  # a scene the loader refuses fails alone, at planning; the others render
        write_spin a 2
        write_spin fast 2
        sed -i 's/"turns": 1/"turns": 40000/' fast.json
        write_spin b 1
        run_versor batch a.json fast.json b.json -q
        expect_no_crash
        expect_status 1
        expect_stderr_contains "scene fast.json (command line) failed"
        expect_dir_holds out a.0001.exr a.0002.exr b.0001.exr
        grep -q '"state": "finished"' batch-report.json || fail "the report was not finished" ;;
    inspect_json_latin1)  # a valid scene whose file name is Latin-1
        write_spin cafe 2
        mv cafe.json "$latin1.json"
        run_versor inspect --json "$latin1.json"
        expect_no_crash
        expect_status 0
        expect_valid_json .stdout
        grep -qF 'caf\ufffd.json' .stdout || grep -qF "caf$(printf '\xef\xbf\xbd').json" .stdout ||
            fail "the scene's path is not in the JSON (with U+FFFD for the Latin-1 byte)" ;;
    batch_latin1)  # the report carries the path, with U+FFFD for the byte, and is finished
        write_spin cafe 1
        mv cafe.json "$latin1.json"
        run_versor batch "$latin1.json" -q
        expect_no_crash
        expect_status 0
        expect_valid_json batch-report.json
        grep -q '"state": "finished"' batch-report.json || fail "the report was left unfinished"
        [[ -f out/cafe.0001.exr ]] || fail "the frame was not rendered" ;;
    compare_json_latin1)  # compare's JSON report names a Latin-1 input
        oiiotool --pattern constant:color=0.5,0.5,0.5 8x8 3 -d float -o "$latin1.exr"
        cp "$latin1.exr" ref.exr
        run_versor compare "$latin1.exr" ref.exr --json report.json
        expect_no_crash
        expect_status 0
        expect_valid_json report.json ;;
    mesh_name_too_long)  # a path the OS refuses (ENAMETOOLONG) is the mesh's error at its place
        write_small_scene scene.json
        long=$(printf 'm%.0s' {1..300})
        sed -i "s|\"shape\": \"sphere\"|\"mesh\": \"$long/a.obj\"|" scene.json
        run_versor render scene.json -o out/frame.exr
        expect_no_crash
        expect_status 1
        expect_stderr_matches '^scene\.json:[0-9]+:[0-9]+: error: /objects/1/mesh: cannot load mesh: .*/a\.obj: cannot open: File name too long'
        [[ ! -e out ]] || fail "the output folder was made" ;;
    *) fail "unknown case $KIND" ;;
esac
exit 0
