from cbl.cli.main import main

raise SystemExit(main())
