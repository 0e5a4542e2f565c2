<ServerManagerConfiguration>
  <!-- SPDX-License-Identifier: GPL-3.0-or-later. Labels are pvpython names: keep them. -->
  <ProxyGroup name="sources">
    <SourceProxy name="MGMParticleReader" class="vtkMGMParticleReader" executive="vtkMGMExecutive" label="MGM Particle Reader">
      <Documentation
        short_help="Read a particle motion from CSV (time, id, x, y, z)."
        long_help="A temporal particle source for the MGM stages.">
        Reads rows of time (or frame), particle id, x, y, z, with an optional header,
        as particles with a ParticleId array, one time step per distinct time.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The CSV motion file.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ReadOnce" command="SetReadOnce" number_of_elements="1" default_values="1" panel_visibility="never">
        <BooleanDomain name="bool"/>
        <Documentation>Under MPI (pvbatch, pvserver): the first rank reads the file and sends the motion to
          the others, which need not see it. Default on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="csv" file_description="MGM particle motion (CSV)"/>
        <ShowInMenu category="MGM"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
