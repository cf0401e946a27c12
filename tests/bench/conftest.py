from __future__ import annotations

import sys
from pathlib import Path

# bench/ is a folder of the checkout, not an installed package
ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))
