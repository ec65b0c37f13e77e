// Entry point of the hypark command line; the commands live in app/.
int main() { return 0; }
