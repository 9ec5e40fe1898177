// The Foxglove client, imported the same way in the browser and in Node. The package ships ES
// modules for bundlers and CommonJS for Node, where only its default export can be seen.
import * as wsProtocol from '@foxglove/ws-protocol';

type Module = typeof wsProtocol;
const loaded: Module = (Reflect.get(wsProtocol, 'default') as Module | undefined)?.FoxgloveClient ? (Reflect.get(wsProtocol, 'default') as Module) : wsProtocol;

export const FoxgloveClient = loaded.FoxgloveClient;
export type FoxgloveClient = InstanceType<Module['FoxgloveClient']>;
export type { Channel, IWebSocket, ServerInfo } from '@foxglove/ws-protocol';
