package qsoccer.sim;

/**
 * Derives a match's seed from the coordinates of its place in a run (run seed, variant, seed
 * index, block, match index, ...) by a splitmix64 hash, so that each match's randomness depends
 * only on where it stands, never on what ran before it or on how many threads run.
 */
public final class Seeds {
    private Seeds() {}

    /** A seed for the given coordinates. */
    public static long derive(long root, long... parts) {
        long h = mix(root ^ 0x6A09E667F3BCC909L);
        for (long p : parts) {
            h = mix(h + 0x9E3779B97F4A7C15L + mix(p));
        }
        return h;
    }

    /** A stable number for a name, to use as a coordinate. */
    public static long of(String name) {
        long h = 0xCBF29CE484222325L;
        for (int i = 0; i < name.length(); i++) {
            h = (h ^ name.charAt(i)) * 0x100000001B3L;
        }
        return h;
    }

    /** The splitmix64 finaliser. */
    static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }
}
