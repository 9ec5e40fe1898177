// Move up, Move down and Delete for the selected property or group, at the foot of its inspector.
import { deleteSelection, nudgeSelectedItem } from '../store/programActions';

export function ItemOrderButtons({ itemId, what }: { itemId: string; what: 'property' | 'group' }) {
  return (
    <div className="button-row">
      <button type="button" onClick={() => nudgeSelectedItem(itemId, -1)}>
        Move up
      </button>
      <button type="button" onClick={() => nudgeSelectedItem(itemId, 1)}>
        Move down
      </button>
      <button type="button" className="danger" onClick={deleteSelection}>
        Delete {what}
      </button>
    </div>
  );
}
