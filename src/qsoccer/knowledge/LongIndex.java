package qsoccer.knowledge;

import java.util.Arrays;

/**
 * An open-addressing hash index from primitive long keys to dense indices 0..size-1, given in
 * insertion order; the caller keeps its values in parallel primitive arrays.
 *
 * <p>Keys are never removed, so linear probing needs no tombstones. Lookups and inserts of known
 * keys allocate nothing; the slot table doubles when it is two-thirds full.
 */
final class LongIndex {
    private static final int MIN_SLOTS = 16;

    private long[] keys;
    private int size;
    /** Index + 1 of the key in each slot, 0 for an empty slot (so a fresh array is all empty). */
    private int[] slots;
    private int mask;

    LongIndex() {
        this(8);
    }

    LongIndex(int expected) {
        int n = MIN_SLOTS;
        while (n * 2 < expected * 3) {
            n <<= 1;
        }
        slots = new int[n];
        mask = n - 1;
        keys = new long[Math.max(8, expected)];
    }

    private LongIndex(LongIndex o) {
        keys = o.keys.clone();
        size = o.size;
        slots = o.slots.clone();
        mask = o.mask;
    }

    /** The number of keys. */
    int size() {
        return size;
    }

    /** The key at a dense index. */
    long key(int index) {
        return keys[index];
    }

    /** The capacity of the dense arrays a caller should keep in step (grows with inserts). */
    int capacity() {
        return keys.length;
    }

    /** The dense index of {@code key}, or -1 if absent. */
    int indexOf(long key) {
        int s = (int) mix(key) & mask;
        while (true) {
            int e = slots[s];
            if (e == 0) {
                return -1;
            }
            if (keys[e - 1] == key) {
                return e - 1;
            }
            s = (s + 1) & mask;
        }
    }

    /** The dense index of {@code key}, inserting it at index {@link #size()} if absent. */
    int insert(long key) {
        int s = (int) mix(key) & mask;
        while (true) {
            int e = slots[s];
            if (e == 0) {
                break;
            }
            if (keys[e - 1] == key) {
                return e - 1;
            }
            s = (s + 1) & mask;
        }
        if (size == keys.length) {
            keys = Arrays.copyOf(keys, keys.length * 2);
        }
        int index = size++;
        keys[index] = key;
        slots[s] = index + 1;
        if (size * 3 > slots.length * 2) {
            rehash(slots.length * 2);
        }
        return index;
    }

    /** A deep copy. */
    LongIndex copy() {
        return new LongIndex(this);
    }

    private void rehash(int n) {
        int[] fresh = new int[n];
        int m = n - 1;
        for (int i = 0; i < size; i++) {
            int s = (int) mix(keys[i]) & m;
            while (fresh[s] != 0) {
                s = (s + 1) & m;
            }
            fresh[s] = i + 1;
        }
        slots = fresh;
        mask = m;
    }

    /** MurmurHash3's 64-bit finaliser: packed keys differ in a few low bits, so they must be spread. */
    static long mix(long h) {
        h ^= h >>> 33;
        h *= 0xff51afd7ed558ccdL;
        h ^= h >>> 33;
        h *= 0xc4ceb9fe1a85ec53L;
        h ^= h >>> 33;
        return h;
    }
}
