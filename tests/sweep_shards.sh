#!/usr/bin/env bash
# Parallel sweeps and shards (README, "Threads and shards of a sweep"):
#  - a quick study with --threads 1 and --threads 3 writes the same files, byte for byte
#    except the columns named as measured time (strip_measured.sh);
#  - the same study split into 2 and into 3 shards and joined by `eulerlab merge` writes
#    the same files as the unsharded run; so does `tune` (its table and its JSON);
#  - bad shards and bad merges are exit 2 with a message, and nothing is written.
# Usage: sweep_shards.sh EULERLAB SCENES_DIR
set -u
exe=$1
scenes=$2
here=$(dirname "$0")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/cli_checks.sh"

same_tree() {  # same_tree A B WHAT: the same files, equal but for measured columns
    (cd "$1" && find . -type f | sort) >"$work/files-a"
    (cd "$2" && find . -type f ! -name 'shard-*.bin' | sort) >"$work/files-b"
    cmp -s "$work/files-a" "$work/files-b" && ok || { fail "$3: different files"; diff "$work/files-a" "$work/files-b"; }
    while read -r f; do
        [ -f "$2/$f" ] || continue
        cmp -s <("$here/strip_measured.sh" "$1/$f") <("$here/strip_measured.sh" "$2/$f") && ok ||
            { fail "$3: $f differs"; diff <("$here/strip_measured.sh" "$1/$f") <("$here/strip_measured.sh" "$2/$f") | head -6; }
    done <"$work/files-a"
}

# tune's table aligns its columns, the measured one too: compare with that column's
# values (the numbers before " us") and the spacing taken out.
table() { sed -E 's/[0-9.e+-]+ us/- us/g; s/ +/ /g' "$1"; }

study=restitution
expect 0 "$study, 1 thread" -- "$exe" study $study --quick --threads 1 --out "$work/t1"
cp "$work/out" "$work/t1.out"
expect 0 "$study, 3 threads" -- "$exe" study $study --quick --threads 3 --out "$work/t3"
same_tree "$work/t1" "$work/t3" "--threads 3 against --threads 1"
cmp -s "$work/t1.out" "$work/out" && ok || fail "the figures printed differ with 3 threads"

for n in 2 3; do
    dirs=()
    for k in $(seq 1 $n); do
        expect 0 "$study shard $k/$n" -- "$exe" study $study --quick --shard $k/$n --threads 2 --out "$work/s$n-$k"
        [ -f "$work/s$n-$k/$study/shard-$k-of-$n.bin" ] && ok || fail "shard $k/$n wrote no record"
        [ -e "$work/s$n-$k/$study/summary.json" ] && fail "shard $k/$n wrote a summary" || ok
        dirs+=("$work/s$n-$k")
    done
    expect 0 "merge $n shards" -- "$exe" merge "${dirs[@]}" --out "$work/m$n"
    same_tree "$work/t1" "$work/m$n" "$n shards merged"
    cmp -s "$work/t1.out" "$work/out" && ok || fail "merge of $n shards printed other figures"
done

scene="$scenes/drop-obstacle.toml"
expect 0 "tune, 1 thread" -- "$exe" tune "$scene" --tolerance 0.5 --threads 1 --json "$work/tune.json"
table "$work/out" >"$work/tune.txt"
expect 0 "tune, 3 threads" -- "$exe" tune "$scene" --tolerance 0.5 --threads 3 --json "$work/tune3.json"
cmp -s "$work/tune.txt" <(table "$work/out") && ok || fail "tune's table differs with 3 threads"
cmp -s <("$here/strip_measured.sh" "$work/tune.json") <("$here/strip_measured.sh" "$work/tune3.json") && ok ||
    fail "tune's JSON differs with 3 threads"
for n in 2 3; do
    dirs=()
    for k in $(seq 1 $n); do
        expect 0 "tune shard $k/$n" -- "$exe" tune "$scene" --tolerance 0.5 --shard $k/$n --out "$work/u$n-$k"
        dirs+=("$work/u$n-$k")
    done
    expect 0 "merge $n tune shards" -- "$exe" merge "${dirs[@]}" --out "$work/um$n"
    cmp -s "$work/tune.txt" <(table "$work/out") && ok || fail "merged tune's table ($n shards) differs"
    cmp -s <("$here/strip_measured.sh" "$work/tune.json") <("$here/strip_measured.sh" "$work/um$n/tune/tune.json") &&
        ok || fail "merged tune's JSON ($n shards) differs"
done

# Bad shards: exit 2, a message, nothing written.
for bad in 3/2 0/2 1/0 2 a/b 1/2/3 -1/2; do
    expect 2 "--shard $bad" -- "$exe" study $study --quick --shard $bad --out "$work/bad"
    expect_stderr "--shard $bad" "--shard $bad"
    expect_no_file "$work/bad" "--shard $bad"
done
expect 2 "tune --shard with --json" -- "$exe" tune "$scene" --tolerance 0.5 --shard 1/2 --json "$work/x.json" --out "$work/bad"
expect_no_file "$work/bad" "tune --shard with --json"

# Bad merges: exit 2, nothing written.
expect 2 "a missing shard" -- "$exe" merge "$work/s3-1" "$work/s3-3" --out "$work/bad"
expect_stderr "shard 2/3 of study $study is missing" "a missing shard"
expect_no_file "$work/bad" "a missing shard"
expect 2 "a duplicate shard" -- "$exe" merge "$work/s2-1" "$work/s2-1" "$work/s2-2" --out "$work/bad"
expect_stderr "are both shard 1/2" "a duplicate shard"
expect_no_file "$work/bad" "a duplicate shard"
expect 2 "shards of different splits" -- "$exe" merge "$work/s2-1" "$work/s3-2" "$work/s3-3" --out "$work/bad"
expect_no_file "$work/bad" "shards of different splits"
expect 0 "a shard of another study" -- "$exe" study tunnelling --quick --shard 2/2 --out "$work/o2"
expect 2 "shards of different studies" -- "$exe" merge "$work/s2-1" "$work/o2" --out "$work/bad"
expect_stderr "is missing" "shards of different studies"
expect_no_file "$work/bad" "shards of different studies"
expect 0 "a tune shard at another tolerance" -- "$exe" tune "$scene" --tolerance 0.25 --shard 2/2 --out "$work/v2"
expect 2 "tune shards of different runs" -- "$exe" merge "$work/u2-1" "$work/v2" --out "$work/bad"
expect_stderr "shards of different runs cannot be merged" "tune shards of different runs"
expect_no_file "$work/bad" "tune shards of different runs"
# An --out that is not a directory (a file, a device, a dangling link, below a file):
# exit 2 before any work, the path named, nothing written through it.
touch "$work/afile"
ln -s "$work/nowhere" "$work/dangling"
for out in "$work/afile" /dev/null "$work/dangling" "$work/afile/sub"; do
    expect 2 "study --out $out" -- "$exe" study $study --quick --out "$out"
    expect_stderr "--out: $out" "study --out $out"
    expect 2 "merge --out $out" -- "$exe" merge "$work/s2-1" "$work/s2-2" --out "$out"
    expect 2 "report --out $out" -- "$exe" report --quick --out "$out"
    expect 2 "tune --out $out" -- "$exe" tune "$scene" --tolerance 0.5 --shard 1/2 --out "$out"
done
[ -e "$work/nowhere" ] && fail "a dangling --out link's target was created" || ok
[ -s "$work/afile" ] && fail "an --out file was written" || ok
[ -c /dev/null ] && ok || fail "/dev/null is no longer a character device"
mkdir -p "$work/empty"
expect 2 "a folder without shards" -- "$exe" merge "$work/empty" --out "$work/bad"
expect_stderr "no shard records" "a folder without shards"
expect_no_file "$work/bad" "a folder without shards"
printf 'not a shard\n' >"$work/empty/shard-1-of-1.bin"
expect 2 "a damaged record" -- "$exe" merge "$work/empty" --out "$work/bad"
expect_stderr "not a shard record" "a damaged record"
expect_no_file "$work/bad" "a damaged record"
cli_summary sweep_shards
