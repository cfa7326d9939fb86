# Every pair of secured participants on one host completes its PKI-DH
# handshake: ten participants on the deployed secured profiles, five
# gnss-gateway identities writing wns_gnss_epoch and five fusion identities
# reading it, started together. Each must authenticate the nine others
# within the probes' 20 s and each reader must match the five writers.
# With the SHM transport beside UDP (as the profiles had it), Fast DDS 2.9.1
# left 1 to 4 of the 45 pairs unauthenticated in every such run.
source "$(dirname "$0")/lib.sh"
K=5
for i in $(seq 1 $K); do
  probe "w$i" write "$SECURE_FILES" secure_gnss_gateway "$DOMAIN" wns_gnss_epoch 20 "$SCENARIO" "dev-$i"
  probe "r$i" read "$SECURE_FILES" secure_fusion "$DOMAIN" wns_gnss_epoch 20
done
for p in "${PIDS[@]}"; do wait "$p" || fail "a probe failed"; done
# authenticated NAME: the distinct remote participants probe NAME authorized.
authenticated() { sed -n 's/^authorized \([^ ]*\) at .*/\1/p' "$WORK/$1.out" | sort -u | wc -l; }
missing=0
for i in $(seq 1 $K); do
  for n in "w$i" "r$i"; do
    a=$(authenticated "$n")
    [ "$a" -eq $((2 * K - 1)) ] || { echo "$n authenticated $a of $((2 * K - 1)) participants" >&2; missing=1; }
  done
  m=$(value "r$i" 'wns_gnss_epoch matched')
  [ "$m" -eq $K ] || { echo "r$i matched $m of $K epoch writers" >&2; missing=1; }
  [ "$(value "r$i" 'wns_gnss_epoch received')" -gt 0 ] || { echo "r$i received no epoch" >&2; missing=1; }
done
[ "$missing" -eq 0 ] || fail "some secured participants did not authenticate or match each other"
echo "PASS: $((2 * K)) secured participants, every one authenticated the $((2 * K - 1)) others;" \
  "each reader matched $K writers and received epochs ($(value r1 'wns_gnss_epoch received') for r1)"
