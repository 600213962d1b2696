package qsoccer.knowledge;

import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;

/**
 * Knowledge transfer between learners of the same role (thesis 5.2): their data merge, and each
 * continues from the merged data.
 */
public final class Transfer {
    private Transfer() {}

    /**
     * A new table holding the data of all {@code tables}: for each (inputs, action) the frequencies
     * add and the average rewards combine weighted by frequency, {@code q = sum(v_i q_i) / sum(v_i)};
     * a pair only some tables hold is kept as they hold it. The inputs are left unchanged.
     */
    public static QTable merge(List<QTable> tables) {
        refuseRepeats(tables);
        QTable merged = new QTable();
        for (QTable t : tables) {
            t.forEach(merged::absorb);
        }
        return merged;
    }

    /**
     * Merges {@code members} and replaces each member's contents with its own copy of the merged
     * data, so that each continues learning from it independently.
     *
     * @return the merged table (a further copy, not shared with any member)
     */
    public static QTable share(List<QTable> members) {
        QTable merged = merge(members);
        for (QTable m : members) {
            m.assign(merged);
        }
        return merged;
    }

    /** The same table twice would count its visits twice. */
    private static void refuseRepeats(List<QTable> tables) {
        Map<QTable, Boolean> seen = new IdentityHashMap<>();
        for (QTable t : tables) {
            if (seen.put(t, Boolean.TRUE) != null) {
                throw new IllegalArgumentException("the same table appears twice in a merge");
            }
        }
    }
}
