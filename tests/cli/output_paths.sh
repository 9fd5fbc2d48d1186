# Where the frame goes: missing folders of the output path are created; a path that cannot be
# written (under a regular file, or naming a folder) is an error naming the path that leaves
# nothing behind, not even a temporary file. Users run as root, where a rename replaces
# anything: only a regular file that is not one of the run's inputs is ever replaced. A device,
# a FIFO, a symbolic link or an input (by device and inode: a hard link is the same file) is
# refused, exit 1, naming it, before anything is rendered, and left exactly as it was. A frame
# path must end in a format Versor writes (exit 2 on the command line): no other format is
# written under its name.
source "$(dirname "$0")/lib.sh"

write_small_scene scene.json

# Missing folders are created, and they end up holding the frame alone.
run_versor render scene.json -q -o new/deeper/frame.exr
expect_status 0
expect_dir_holds new deeper
expect_dir_holds new/deeper frame.exr
oiiotool --info new/deeper/frame.exr >/dev/null || fail "new/deeper/frame.exr is not a readable image"

# Under /dev/null, which is not a folder.
run_versor render scene.json -q -o /dev/null/x.exr
expect_status 1
expect_stderr_contains "/dev/null/x.exr"
[[ -c /dev/null ]] || fail "/dev/null is no longer a character device"

# Under a regular file of ours, so that "nothing behind" can be checked.
echo "not a folder" >blocker
mkdir out
run_versor render scene.json -q -o blocker/frame.exr
expect_status 1
expect_stderr_contains "blocker/frame.exr"
[[ "$(cat blocker)" == "not a folder" ]] || fail "the regular file in the way was changed"

# The output name is a folder: the temporary file can be written beside it, but the final
# rename fails, and the temporary must go.
mkdir out/frame.exr
run_versor render scene.json -q -o out/frame.exr
expect_status 1
expect_stderr_contains "out/frame.exr"
expect_dir_holds out frame.exr
expect_empty_dir out/frame.exr
expect_dir_holds . .stderr .stdout blocker new out scene.json
rm -r blocker new out

# A frame's name says its format (.exr, or a .png/.jpg/.tif picture): out.gif and a name without
# an extension are bad command lines, and nothing is written under them. /dev/null is not even
# looked at. The turntable's frames are EXR only.
for name in out.gif out /dev/null; do
    run_versor render scene.json -q -o "$name"
    expect_status 2
    expect_stderr_contains "expected a file name ending in .exr (scene-linear OpenEXR), .png, .jpg"
done
[[ -c /dev/null ]] || fail "/dev/null is no longer a character device"
run_versor turntable scene.json -o spin.png
expect_status 2
expect_stderr_contains "expected a file name ending in .exr (these frames are written as OpenEXR only)"
sed 's|"render"|"output": { "path": "frame.bmp" }, "render"|' scene.json >png-scene.json
run_versor render png-scene.json -q
expect_status 1
expect_stderr_contains "/output/path"
expect_stderr_contains "expected a file name ending in .exr"
echo "scene.json -o frame.gif" >jobs.txt
run_versor batch --job-file jobs.txt -q --report report.json
expect_status 2
expect_stderr_contains "jobs.txt:1"
expect_stderr_contains "expected a file name ending in .exr"
rm png-scene.json jobs.txt
expect_dir_holds . .stderr .stdout scene.json

# A FIFO named as the frame: opening it to write would block, renaming over it would destroy it.
mkfifo pipe.exr
run_versor render scene.json -q -o pipe.exr
expect_status 1
expect_stderr_contains "pipe.exr: exists and is a FIFO, not a regular file"
[[ -p pipe.exr ]] || fail "the FIFO was replaced"
# ... and as the preview beside the frame: refused before the frame is rendered or written.
sed 's|"render"|"output": { "preview": true }, "render"|' scene.json >preview-scene.json
mkfifo shot.png
run_versor render preview-scene.json -q -o shot.exr
expect_status 1
expect_stderr_contains "shot.png: exists and is a FIFO, not a regular file"
[[ ! -e shot.exr ]] || fail "the frame was written although its preview's path was refused"
[[ -p shot.png ]] || fail "the FIFO under the preview's name was replaced"
rm pipe.exr shot.png preview-scene.json

# A symbolic link is refused whatever it points to: the rename would replace the link, and
# writing through it would let a link aim a root process's output anywhere.
echo "precious" >kept.exr
ln -s kept.exr link.exr
run_versor render scene.json -q -o link.exr
expect_status 1
expect_stderr_contains "link.exr: is a symbolic link"
[[ -L link.exr && "$(cat kept.exr)" == "precious" ]] || fail "the link or the file it points to was changed"
rm kept.exr link.exr

# A character device of our own (mknod needs root, as users run): /dev/null's twin, where
# breaking the rule costs only this folder's node.
if [[ $(id -u) == 0 ]]; then
    mknod null.exr c 1 3
    run_versor render scene.json -q -o null.exr
    expect_status 1
    expect_stderr_contains "null.exr: exists and is a character device"
    [[ -c null.exr ]] || fail "the character device was replaced"
    rm null.exr
fi

# /dev/null and /dev/full themselves, where no extension rule stops them first: the batch report.
for device in /dev/null /dev/full; do
    run_versor batch scene.json -q --report "$device"
    expect_status 1
    expect_stderr_contains "$device: exists and is a character device"
    [[ -c "$device" ]] || fail "$device is no longer a character device"
done
rm -rf renders

# The run's own inputs, recognised by device and inode, not by name: the scene file (through a
# hard link named .exr), its OBJ mesh and its environment map.
cp scene.json scene.copy
ln scene.json scene-link.exr
run_versor render scene.json -q -o scene-link.exr
expect_status 1
expect_stderr_contains "scene-link.exr: is an input of this run (scene.json)"
cmp -s scene.json scene.copy || fail "the scene file was overwritten"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >tri.obj
cp tri.obj tri.copy
ln tri.obj tri.exr
oiiotool --pattern constant:color=0.5,0.6,0.7 8x4 3 -d half -o sky.exr
cp sky.exr sky.copy
sed -e 's|"shape": "sphere"|"mesh": "tri.obj"|' -e 's|"color": \[0.5, 0.6, 0.7\]|"map": "sky.exr"|' scene.json >mesh-scene.json
for input in tri.exr sky.exr; do
    run_versor render mesh-scene.json -q -o "$input"
    expect_status 1
    expect_stderr_contains "$input: is an input of this run"
done
cmp -s tri.obj tri.copy || fail "the OBJ mesh was overwritten"
cmp -s sky.exr sky.copy || fail "the environment map was overwritten"
# The same in a batch (a job line's -o) and for the batch's report.
echo "mesh-scene.json -o sky.exr" >jobs.txt
run_versor batch --job-file jobs.txt -q --report report.json
expect_status 1
expect_stderr_contains "sky.exr: is an input of this run"
cmp -s sky.exr sky.copy || fail "the environment map was overwritten by a batch"
run_versor batch --job-file jobs.txt -q --report jobs.txt
expect_status 1
expect_stderr_contains "jobs.txt: is an input of this run"
[[ "$(cat jobs.txt)" == "mesh-scene.json -o sky.exr" ]] || fail "the job file was overwritten by the report"
run_versor batch --job-file jobs.txt -q --write-plan jobs.txt
expect_status 1
expect_stderr_contains "jobs.txt: is an input of this run"
[[ "$(cat jobs.txt)" == "mesh-scene.json -o sky.exr" ]] || fail "the job file was overwritten by the plan"
expect_dir_holds . .stderr .stdout jobs.txt mesh-scene.json report.json scene-link.exr scene.copy scene.json sky.copy \
    sky.exr tri.copy tri.exr tri.obj

# compare: an HTML page over one of the images compared is refused before any work.
cp sky.exr ref.exr
run_versor compare sky.exr ref.exr --html ref.exr
expect_status 4
expect_stderr_contains "ref.exr: is an input of this run"
cmp -s ref.exr sky.copy || fail "the reference image was overwritten by the HTML report"

# turntable: a scene file written over the model it is made from (--force allows replacing an
# earlier scene, never an input).
run_versor turntable tri.obj --scene-out tri.exr --force --no-render -q
expect_status 1
expect_stderr_contains "tri.exr: is an input of this run"
cmp -s tri.obj tri.copy || fail "the turntable's scene file overwrote its model"
