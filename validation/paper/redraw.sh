#!/usr/bin/env bash
# Redraw every figure of validation/paper/ from the committed tables and re-test the claims:
#   bash validation/paper/redraw.sh
# fig3b/campaign_*.png (against phi), fig9a/ and fig9b/campaign_*.png (against mu),
# fig9a/examples_*.png (MSD, g(r, theta), S(q_y), C_yy of four example states), claims.json
# and claims_table.md, cost.md (the campaigns' CPU time). Uses Debian's /usr/bin/python3 (numpy, matplotlib).
set -euo pipefail
cd "$(dirname "$0")/../.."
declare -A x_axis=([fig3b]=particles.volume_fraction [fig9a]=contact.friction [fig9b]=contact.friction)
for fig in fig3b fig9a fig9b; do
  if [ -f "validation/paper/$fig/campaign.json" ]; then
    /usr/bin/python3 scripts/plot_campaign.py "validation/paper/$fig" --x "${x_axis[$fig]}"
  else
    echo "redraw: validation/paper/$fig/campaign.json not there yet"
  fi
done
if [ -d validation/paper/fig9a/examples ]; then
  /usr/bin/python3 validation/paper/plot_examples.py
fi
/usr/bin/python3 validation/paper/claims.py validation/paper > validation/paper/claims_table.md
/usr/bin/python3 validation/paper/cost.py validation/paper > validation/paper/cost.md
echo "redraw: validation/paper/claims.json, validation/paper/claims_table.md, validation/paper/cost.md"
