"""The result set as a hash chain: every record verified against its own content hash and
against the hash recorded by each record made from it (``chain``), and the check that ends
every workflow invocation (``verify``): no run finishes while a record the report depends
on is missing, unreadable or changed."""
