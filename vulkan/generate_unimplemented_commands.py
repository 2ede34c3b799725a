#!/usr/bin/env python3
"""Generates the callable stand-ins for Vulkan commands vksim does not implement yet.

Every command of Vulkan 1.0 to 1.3 (the <feature> blocks of the Khronos registry, vk.xml, that
Debian's libvulkan-dev ships in /usr/share/vulkan/registry) gets a function of exactly its
signature that reports "<command> is not implemented" through vulkan/unimplemented.h and fails:
VK_ERROR_FEATURE_NOT_PRESENT for commands that return a VkResult, a marked command buffer for
vkCmd* (vkEndCommandBuffer and vkQueueSubmit then fail), zero or nothing otherwise. Handle and
count outputs are cleared so that an application that goes on does not read garbage, and
destroying a null handle stays the silent no-op the spec makes it. entry_points.cpp hands these
out only for names it has no implementation of, so implementing a command needs no change here.
Extension names that alias a core command (vkCmdCopyImage2KHR) are listed with their
extension, and are handed out only while vksim advertises that extension.

Output (--out, included by nothing; it defines vksim::icd::UnimplementedCommands()):
  a table {name, level, function, extension or null}, sorted by name.
A second output (--names) lists the core command names, one per line, for the tests.

Run by the build (vulkan/CMakeLists.txt); do not edit the outputs. By hand:
  generate_unimplemented_commands.py --registry /usr/share/vulkan/registry/vk.xml \
      --out unimplemented_commands.cpp --names core_commands.txt
"""
import argparse
import xml.etree.ElementTree as ET

CORE_FEATURES = ('VK_VERSION_1_0', 'VK_VERSION_1_1', 'VK_VERSION_1_2', 'VK_VERSION_1_3')
DISPATCHABLE = ('VkInstance', 'VkPhysicalDevice', 'VkDevice', 'VkQueue', 'VkCommandBuffer')
# The loader's own commands: always implemented by the driver (entry_points.h), never stubbed.
GLOBAL_COMMANDS = ('vkCreateInstance', 'vkEnumerateInstanceExtensionProperties',
                   'vkEnumerateInstanceLayerProperties', 'vkEnumerateInstanceVersion',
                   'vkGetInstanceProcAddr', 'vkGetDeviceProcAddr')


class Param:
    def __init__(self, element):
        self.type = element.find('type').text
        self.name = element.find('name').text
        self.declaration = ' '.join(''.join(element.itertext()).split())
        text_before_name = element.text or ''
        for child in element:
            if child.tag == 'name':
                break
            text_before_name += (child.text or '') + (child.tail or '')
        self.is_pointer = '*' in text_before_name
        self.is_const = text_before_name.strip().startswith('const')
        self.length = element.get('len')


class Command:
    def __init__(self, element):
        proto = element.find('proto')
        self.name = proto.find('name').text
        self.return_type = proto.find('type').text
        self.params = [Param(p) for p in element.findall('param')]


def read_registry(path):
    root = ET.parse(path).getroot()
    handles = {t.get('name') or t.findtext('name') for t in root.iter('type')
               if t.get('category') == 'handle'}
    commands, aliases = {}, {}
    for element in root.find('commands').findall('command'):
        if element.get('alias'):
            aliases[element.get('name')] = element.get('alias')
        else:
            command = Command(element)
            commands[command.name] = command
    core = []
    for feature in root.findall('feature'):
        if feature.get('name') in CORE_FEATURES and 'vulkan' in feature.get('api', 'vulkan').split(','):
            for require in feature.findall('require'):
                for c in require.findall('command'):
                    if c.get('name') not in core:
                        core.append(c.get('name'))
    # Extension names of core commands: (alias, core command, extension).
    core_set = set(core)
    extension_aliases = []
    for extension in root.find('extensions').findall('extension'):
        if 'vulkan' not in extension.get('supported', '').split(','):
            continue
        for require in extension.findall('require'):
            for c in require.findall('command'):
                name = c.get('name')
                target = aliases.get(name)
                if target in core_set:
                    extension_aliases.append((name, target, extension.get('name')))
    return handles, commands, core, extension_aliases


def level_of(command):
    first = command.params[0].type
    if first == 'VkInstance':
        return 'kInstance'
    if first == 'VkPhysicalDevice':
        return 'kPhysicalDevice'
    return 'kDevice'


def body(command, handles):
    """The statements of the stand-in."""
    lines = []
    first = command.params[0]
    if command.name.startswith(('vkDestroy', 'vkFree')) and len(command.params) > 1 and \
            command.params[1].type in handles and not command.params[1].is_pointer:
        lines.append(f'if ({command.params[1].name} == VK_NULL_HANDLE) return{"" if command.return_type == "void" else " VK_SUCCESS"};')
    # Clear outputs: handles (one, or an array with a count parameter) and enumeration counts.
    value_params = {p.name for p in command.params if not p.is_pointer}
    for p in command.params[1:]:
        if not p.is_pointer or p.is_const:
            continue
        if p.type in handles:
            if p.length and p.length in value_params:
                lines.append(f'for (uint32_t i = 0; i < {p.length}; ++i) {p.name}[i] = VK_NULL_HANDLE;')
            elif p.length is None:
                lines.append(f'*{p.name} = VK_NULL_HANDLE;')
        elif p.type == 'uint32_t' and p.name.endswith('Count'):
            lines.append(f'if ({p.name} != nullptr) *{p.name} = 0;')
    call = f'ReportUnimplementedCommand("{command.name}", {first.name})'
    if command.return_type == 'VkResult':
        lines.append(f'return {call};')
    elif command.return_type == 'void':
        lines.append(f'{call};')
    else:
        lines.append(f'{call};')
        lines.append(f'return {command.return_type}{{}};')
    return lines


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('--registry', required=True)
    parser.add_argument('--out', required=True)
    parser.add_argument('--names', required=True)
    args = parser.parse_args()
    handles, commands, core, extension_aliases = read_registry(args.registry)
    stubbed = [name for name in core if name not in GLOBAL_COMMANDS]
    out = [
        '// Generated by vulkan/generate_unimplemented_commands.py from the Vulkan registry (vk.xml).',
        '// Do not edit: rebuild to regenerate. One stand-in per Vulkan 1.0-1.3 command; see the',
        '// generator for what they do and vulkan/unimplemented.h for how they report.',
        '#include "vulkan/unimplemented.h"',
        '',
        'namespace vksim::icd {',
        'namespace {',
        '',
    ]
    for name in stubbed:
        command = commands[name]
        params = ', '.join('[[maybe_unused]] ' + p.declaration for p in command.params)
        out.append(f'VKAPI_ATTR {command.return_type} VKAPI_CALL Unimplemented_{name}({params}) {{')
        out.extend('  ' + line for line in body(command, handles))
        out.append('}')
        out.append('')
    out.append('}  // namespace')
    out.append('')
    entries = [(name, level_of(commands[name]), name, 'nullptr') for name in stubbed]
    entries += [(alias, level_of(commands[target]), target, f'"{extension}"')
                for alias, target, extension in extension_aliases if target in stubbed]
    entries.sort()
    out.append('std::span<const UnimplementedCommand> UnimplementedCommands() {')
    out.append('  static const UnimplementedCommand kTable[] = {')
    for name, level, target, extension in entries:
        out.append(f'      {{"{name}", CommandLevel::{level},')
        out.append(f'       reinterpret_cast<PFN_vkVoidFunction>(&Unimplemented_{target}), {extension}}},')
    out.append('  };')
    out.append('  return kTable;')
    out.append('}')
    out.append('')
    out.append('}  // namespace vksim::icd')
    with open(args.out, 'w') as f:
        f.write('\n'.join(out) + '\n')
    with open(args.names, 'w') as f:
        f.write('\n'.join(core) + '\n')


if __name__ == '__main__':
    main()
