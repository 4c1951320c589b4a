<ServerManagerConfiguration>
  <!-- The OpenVDB reader in ParaView: File > Open on a .vdb file (ReaderFactory), the grids
       as an array selection. -->
  <ProxyGroup name="sources">
    <SourceProxy name="OpenVDBReader" class="vtkOpenVDBReader" label="OpenVDB Reader">
      <Documentation short_help="Reads the float and vector grids of an OpenVDB file."
                     long_help="Reads OpenVDB (.vdb) files as image data.">
        Each selected grid becomes a point array, sampled at the voxel centres over the
        active voxels' bounding box (inactive voxels hold the grid's background). Selected
        grids must share one transform; a rotated or sheared transform keeps only its voxel
        size and translation, with a warning.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .vdb file to read.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="GridInfo" command="GetGridSelection"
                            number_of_elements_per_command="2" information_only="1"
                            si_class="vtkSIDataArraySelectionProperty"/>
      <StringVectorProperty name="Grids" command="GetGridSelection"
                            information_property="GridInfo" number_of_elements_per_command="2"
                            element_types="2 0" repeat_command="1"
                            si_class="vtkSIDataArraySelectionProperty">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property function="ArrayList" name="GridInfo"/>
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>
          The file's float, double and vector grids to read (all by default). Grids of other
          types (masks, integers, points) are not listed.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="MemoryLimit" command="SetMemoryLimit" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          The largest dense image the reader allocates, in MiB; larger selections are refused
          with an error. 0 (the default) means half the machine's physical memory.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="vdb" file_description="OpenVDB Files"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
