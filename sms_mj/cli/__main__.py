import sys

from sms_mj.cli import main

sys.exit(main())
