// A source of a library folder missing from the layer list (layering.detects_unlisted_folder).
int NewLib() { return 0; }
