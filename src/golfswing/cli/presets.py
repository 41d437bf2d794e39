"""``golfswing presets``: list the shipped presets and print one as TOML."""

from __future__ import annotations

import click

from golfswing.params.presets import load_preset, preset_description, preset_names, preset_toml


@click.group(invoke_without_command=True)
@click.pass_context
def presets(context: click.Context) -> None:
    """List the shipped parameter presets."""
    if context.invoked_subcommand is not None:
        return
    for name in preset_names():
        click.echo(f"{name:<20} {load_preset(name).model:<11} {preset_description(name)}")


@presets.command("show")
@click.argument("name")
def show(name: str) -> None:
    """Print preset NAME as TOML that --params accepts back."""
    click.echo(preset_toml(name), nl=False)


def register(group: click.Group) -> None:
    group.add_command(presets)
