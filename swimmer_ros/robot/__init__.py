"""Robot descriptions: the one file that says which swimmer every tool and node works on."""
